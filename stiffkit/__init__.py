"""stiffkit: stiffness analysis of parallel mechanisms.

The package behind the stiffkit book.  Every derivation of the book lives
here; the chapters only call it.

Modules (one step of the method each):

- :mod:`stiffkit.errors` -- the exceptions stiffkit raises.
- :mod:`stiffkit.checks` -- input validators shared by all modules.
- :mod:`stiffkit.springs` -- one-dimensional series/parallel spring algebra
  (Nagai & Liu, section II).
"""
from .errors import (
    InvalidParameterError,
    ShapeError,
    SingularStiffnessError,
    StiffkitError,
    UnreachableError,
)

__version__ = "0.1.0"

__all__ = [
    "__version__",
    "StiffkitError",
    "InvalidParameterError",
    "ShapeError",
    "SingularStiffnessError",
    "UnreachableError",
]
