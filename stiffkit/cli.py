"""The ``stiffkit`` command.

``stiffkit report MECHANISM.yaml [-o REPORT.html]`` writes a stiffness report
(an HTML page and the executed notebook beside it, ``REPORT.ipynb``);
``stiffkit --version`` prints the version.

Exit status: 0 success, 2 bad input, an output target that cannot be written
or a usage error (one line on stderr naming the key path or the file,
nothing written), 1 the analysis or the writing itself failed (one line,
nothing written).  ``--check`` and ``--help`` import neither the Jupyter
client nor nbformat.
"""
from __future__ import annotations

import argparse
import sys
import time
from typing import Sequence

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # usage errors: status 2, as argparse does, one line
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")


def _version() -> str:
    from . import __version__
    return f"stiffkit {__version__}"


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="stiffkit", description="Stiffness analysis of parallel mechanisms.")
    p.add_argument("--version", action="version", version=_version())
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    r = sub.add_parser("report", help="write a stiffness report of a mechanism description file",
                       description="Validate MECHANISM.yaml, analyse it by executing the report notebook, "
                                   "and write REPORT.html and the executed REPORT.ipynb beside it.")
    r.add_argument("description", metavar="MECHANISM.yaml", help="the description file (YAML, UTF-8, at most 1 MB)")
    r.add_argument("-o", "--output", metavar="REPORT.html",
                   help="HTML page to write (default: MECHANISM.html in the current directory)")
    r.add_argument("--force", action="store_true",
                   help="replace an existing read-only REPORT.html / REPORT.ipynb")
    bar = r.add_mutually_exclusive_group()
    bar.add_argument("--progress", dest="progress", action="store_true", default=None,
                     help="always show the progress bar of long analyses (default: on a terminal)")
    bar.add_argument("--no-progress", dest="progress", action="store_false",
                     help="never show the progress bar")
    r.add_argument("--check", action="store_true",
                   help="only validate the description file and the output target (nothing is written)")
    r.add_argument("--timeout", type=int, default=900, help="seconds per notebook cell (default 900)")
    return p


def _line(text: object) -> str:
    """One line: messages that carry arrays or tracebacks never span several."""
    return " ".join(str(text).split())


def _say(text: str) -> None:
    print(_line(text), file=sys.stderr)


def _warn(warnings: list[dict]) -> None:
    from .report.plausibility import format_warning
    for w in warnings:
        _say(f"stiffkit report: warning: {format_warning(w)}")


def _own_process() -> None:
    """Settings for the command's own process only (``main()`` called without ``argv``).

    * jsonschema (imported by nbformat) does not build its RFC 3987 grammar:
      when the optional package ``rfc3987_syntax`` is installed (JupyterLab's
      environment pulls it in), ``import jsonschema`` compiles an Earley
      grammar for the ``iri`` format, 3 s on a 2-core machine, longer than
      the rest of a report.  The notebook schema has no ``iri`` field;
      jsonschema skips that one format checker when the package is absent.
    * numba is not imported: the command evaluates the model at a handful of
      poses (numpy); the compiled 3-PUU kernels are used by the report's
      kernel, a process of its own, which is not affected.  Saves 0.7 s of
      ``--check`` of a 3-PUU description.

    A module already loaded is left alone; a caller of :func:`main` with an
    argument list (a test, a script) gets none of this.
    """
    for name in ("rfc3987_syntax", "numba"):
        if name not in sys.modules:
            sys.modules[name] = None        # import -> ImportError, which jsonschema and stiffkit.puu expect


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``stiffkit`` console script; returns the exit status.

    Called without ``argv`` (the command itself) a finished report ends the
    process at once (``_leave``); with an argument list it returns.
    """
    if argv is None:
        _own_process()
        status = _main(argv)
        if status == 0 and _REPORTED:
            _leave(status)
        return status
    return _main(argv)


#: set when a report was written: what is left to do is to exit
_REPORTED: list = []


def _leave(status: int) -> None:
    """End the command's process after a report: flush, then ``os._exit``.

    The report is written (renamed into place) and the kernel is shut down
    and waited for (``execute.run``); what the interpreter would still do is
    tear down the modules of the Jupyter client, zmq and matplotlib, 0.05-0.1 s
    of every report.  Exit handlers are skipped: nothing of the command's
    needs them any more (the kernel's connection file is removed at its
    shutdown).
    """
    import os
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:           # noqa: BLE001 -- a closed stream: nothing to flush
            pass
    os._exit(status)


def _main(argv: Sequence[str] | None) -> int:
    args = _parser().parse_args(argv)
    if args.command is None:
        _parser().print_help(sys.stderr)
        return 2
    from .report.output import OutputError, check_target
    from .report.schema import DescriptionError
    from .report.execute import default_output
    name = args.description
    out = args.output if args.output is not None else default_output(name)
    if args.check:
        from .report.build import check_model
        from .report.plausibility import check
        from .report.schema import read_description
        try:
            if args.output is not None:          # only an output named on the command line is checked
                check_target(out, args.force)
            desc = read_description(name)[0]
            warnings = check(desc, check_model(desc))
        except OutputError as exc:
            _say(f"stiffkit report: error: {exc}")
            return 2
        except DescriptionError as exc:
            _say(f"stiffkit report: error: {name}: {exc}")
            return 2
        _warn(warnings)
        _say(f"{name}: ok, {len(warnings)} warning{'s' if len(warnings) != 1 else ''}")
        return 0

    def bar(total, desc):
        from tqdm import tqdm
        disable = None if args.progress is None else not args.progress
        return tqdm(total=total, desc=desc, file=sys.stderr, disable=disable, leave=False)

    from .report.execute import ReportError, run
    t0 = time.perf_counter()
    try:
        res = run(name, out, progress=bar, timeout=args.timeout, force=args.force)
    except OutputError as exc:
        _say(f"stiffkit report: error: {exc}")
        return 2
    except DescriptionError as exc:
        _say(f"stiffkit report: error: {name}: {exc}")
        return 2
    except ReportError as exc:
        _say(f"stiffkit report: error: {name}: {exc}")
        return 1
    except KeyboardInterrupt:
        _say("stiffkit report: interrupted (nothing written)")
        return 130
    _warn(res["warnings"])
    from .report.analysis import summary_line
    n = len(res["warnings"])
    _say(f"wrote {res['html']}: {summary_line(res['results'])}, {n} warning{'s' if n != 1 else ''} "
         f"({time.perf_counter() - t0:.1f} s; notebook {res['ipynb'].name})")
    _REPORTED.append(res["html"])
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
