"""``python -m stiffkit report MECHANISM.yaml [-o REPORT.html]``."""
import sys

from .cli import main

if __name__ == "__main__":      # not on import (pytest --doctest-modules imports every module)
    sys.exit(main())
