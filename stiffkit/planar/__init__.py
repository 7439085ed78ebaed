"""The planar engine: Nagai & Liu §III-C-2 (steps 1-6) for planar parallel mechanisms.

Public API: :class:`~stiffkit.planar.element.Beam`, :class:`~stiffkit.planar.arm.Arm`, :class:`~stiffkit.planar.mechanism.Mechanism`; the step
functions live in :mod:`.element` (eq. (11), §III-D), :mod:`.transfer`
(eq. (27)), :mod:`.arm` (eq. (20)) and :mod:`.mechanism` (eqs. (21), (22)).

>>> import math
>>> from stiffkit.planar import Arm, Beam, Mechanism
>>> link = Beam(E=1.0, A=1.0, I=1.0)
>>> arm = Arm([(0, 0), (1, 0)], [math.inf, 0], [link])   # clamped base, passive tip
>>> Mechanism([arm]).stiffness().round(6)   # axial 1/(L/EA), bending 1/(L^3/3EI)
array([[1., 0., 0.],
       [0., 3., 0.],
       [0., 0., 0.]])
"""
from .arm import Arm, passive_symbol
from .element import Beam, element_compliance, joint_compliance, link_compliance
from .mechanism import Mechanism
from .transfer import load_direction, module_compliance, transfer_matrix

__all__ = ["Beam", "Arm", "Mechanism", "passive_symbol", "link_compliance", "joint_compliance",
           "element_compliance", "transfer_matrix", "module_compliance", "load_direction"]
