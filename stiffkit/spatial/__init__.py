"""The spatial engine: Nagai & Liu §III-C-1 (steps 1-6) for spatial parallel mechanisms.

Public API: :class:`~stiffkit.spatial.elements.Beam`, :class:`~stiffkit.spatial.elements.Joint`, :class:`~stiffkit.spatial.arm.Arm` (also
:meth:`~stiffkit.spatial.arm.Arm.from_dh`), :class:`~stiffkit.spatial.mechanism.Mechanism`; the step functions are
:func:`~stiffkit.spatial.elements.element_compliance` (eq. (10)), :func:`~stiffkit.spatial.transfer.transfer_matrix` /
:func:`~stiffkit.spatial.transfer.transfer_compliance` (eq. (19), and eq. (27) for 2x2 input),
:func:`~stiffkit.spatial.transfer.jacobian_ijT` (eq. (14)) and :func:`~stiffkit.spatial.transfer.module_compliance_eq18`
(eq. (18)); eqs. (20)-(22) are the shared :mod:`stiffkit.assembly`.

Twists are (translation, rotation), wrenches (force, moment), about one
reference point with base-frame axes; SI units.

Symbols: any input may be a sympy expression and the result is then a sympy
``Matrix`` (same code path).  Symbolic stiffnesses and section constants
with numeric or rational geometry are quick; symbolic *angles* make every
entry a trigonometric expression, and the exact 5x5/6x6 inverses of the
passive limit then take minutes -- use numbers (or ``lambdify`` a closed form)
for sweeps over poses.

>>> import math
>>> from stiffkit.spatial import Arm, Beam, Joint, Mechanism
>>> beam = Beam(E=1.0, G=1.0, A=1.0, Iy=1.0, Iz=1.0, J=1.0)
>>> arm = Arm([(0, 0, 0), (1, 0, 0)], [Joint('R', (0, 0, 1), math.inf), Joint('R', (0, 0, 1), 0)], [beam])
>>> Mechanism([arm]).stiffness().diagonal().round(6).tolist()
[1.0, 3.0, 12.0, 1.0, 4.0, 0.0]
"""
from .arm import Arm, dh_transform, passive_symbol
from .elements import Beam, Joint, beam_local_compliance, element_compliance, rotation_block
from .mechanism import Mechanism
from .transfer import (jacobian_ijT, module_compliance_eq18, transfer_compliance, transfer_matrix,
                       transfer_stiffness)

__all__ = ["Beam", "Joint", "Arm", "Mechanism", "dh_transform", "passive_symbol",
           "beam_local_compliance", "element_compliance", "rotation_block", "transfer_matrix",
           "transfer_compliance", "transfer_stiffness", "jacobian_ijT", "module_compliance_eq18"]
