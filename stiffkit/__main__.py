"""``python -m stiffkit report MECHANISM.yaml [-o REPORT.html]``."""
import sys

from .cli import main

sys.exit(main())
