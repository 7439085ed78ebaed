"""``stiffkit report``: a stiffness report for an engineer's own mechanism.

A short YAML description file (kinds ``planar``, ``spatial``, ``puu3``; format
in :mod:`.schema` and the book page "Analyse your own mechanism") is
validated, turned into a model of the engines, and analysed by executing a
template notebook; the executed notebook and a self-contained HTML page are
written.

- :func:`~stiffkit.report.execute.run` -- the whole report (also ``stiffkit report FILE -o OUT.html``).
- :func:`~stiffkit.report.schema.load` / :func:`~stiffkit.report.schema.loads` -- read and validate a description.
- :func:`~stiffkit.report.execute.read_results` -- the numbers of an executed report.
- :class:`~stiffkit.report.schema.DescriptionError` -- bad input, with the key path at fault.
"""
from .execute import ReportError, read_results, results_of, run, show_outputs
from .schema import DescriptionError, load, loads

__all__ = ["run", "load", "loads", "read_results", "results_of", "show_outputs", "DescriptionError", "ReportError"]
