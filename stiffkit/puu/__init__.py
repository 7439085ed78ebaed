"""The 3-PUU translational parallel machine of Li & Xu (2008).

A subpackage of three concepts:

- :mod:`stiffkit.puu.model` -- the machine :class:`PUU3`: kinematics (eq. (1)),
  the overall Jacobian (eqs. (5), (8), (11), (9)), the compliances
  (eqs. (12)-(17)) and K = J^T chi J (eq. (21)), vectorised over poses;
- :mod:`stiffkit.puu.kernels` -- the compiled (numba) loop over poses and the
  small dense algebra it shares with ``stiffkit.puu.design_kernel``, the
  compiled loop over designs x poses;
- :mod:`stiffkit.puu.layout` -- the index maps of those kernels (parameter
  vector, pose status codes, per-design results);

and :mod:`stiffkit.puu.batch`, the batched evaluator of many designs over a
workspace that :mod:`stiffkit.design` optimises with.

    >>> import numpy as np
    >>> from stiffkit.puu import PUU3
    >>> m = PUU3()
    >>> np.round(m.home(), 4) + 0.0        # (+ 0.0 turns -0. into 0.)
    array([ 0.    ,  0.    , -0.2236])
    >>> np.round(m.stiffness(m.home())[2, 2] / 1e7, 4)
    np.float64(22.7228)
"""
from __future__ import annotations

import importlib

__all__ = ["PUU3", "HAVE_NUMBA", "evaluate_designs", "DesignScores", "workspace_offsets",
           "STATUS_OK", "STATUS_NO_ROOT", "STATUS_STROKE", "STATUS_CONE", "STATUS_SINGULAR",
           "STATUS_NAMES"]

# the names are imported on first use (PEP 562): ``from stiffkit.puu import PUU3`` loads the model (and
# numba through its kernels) but not the batched evaluator of many designs (batch, design_kernel);
# ``stiffkit.puu.<module>`` imports work as for any package
_WHERE = {"PUU3": "model", "HAVE_NUMBA": "kernels", "evaluate_designs": "batch", "DesignScores": "batch",
          "workspace_offsets": "batch", **{n: "layout" for n in __all__ if n.startswith("STATUS_")}}


def __getattr__(name: str):
    if name in _WHERE:
        value = getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
