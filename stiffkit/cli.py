"""The ``stiffkit`` command.

``stiffkit report MECHANISM.yaml [-o REPORT.html]`` writes a stiffness report
(an HTML page and the executed notebook beside it, ``REPORT.ipynb``).

Exit status: 0 success, 2 bad input or usage (one message on stderr naming
the key path, nothing written), 1 the analysis itself failed.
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


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="stiffkit", description="Stiffness analysis of parallel mechanisms.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    r = sub.add_parser("report", help="write a stiffness report of a mechanism description file",
                       description="Validate MECHANISM.yaml, analyse it by executing the report notebook, "
                                   "and write REPORT.html and the executed REPORT.ipynb beside it.")
    r.add_argument("description", metavar="MECHANISM.yaml", help="the description file (YAML)")
    r.add_argument("-o", "--output", metavar="REPORT.html",
                   help="HTML page to write (default: MECHANISM.html in the current directory)")
    bar = r.add_mutually_exclusive_group()
    bar.add_argument("--progress", dest="progress", action="store_true", default=None,
                     help="always show the progress bar of long analyses (default: on a terminal)")
    bar.add_argument("--no-progress", dest="progress", action="store_false",
                     help="never show the progress bar")
    r.add_argument("--check", action="store_true",
                   help="only validate the description file (nothing is written)")
    r.add_argument("--timeout", type=int, default=900, help="seconds per notebook cell (default 900)")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``stiffkit`` console script; returns the exit status."""
    args = _parser().parse_args(argv)
    if args.command is None:
        _parser().print_help(sys.stderr)
        return 2
    from .report.execute import ReportError, run
    from .report.schema import DescriptionError
    name = args.description
    if args.check:
        from .report.build import check_model
        from .report.schema import load
        try:
            check_model(load(name))
        except DescriptionError as exc:
            print(f"stiffkit report: error: {name}: {exc}", file=sys.stderr)
            return 2
        print(f"{name}: ok", file=sys.stderr)
        return 0

    def bar(total, desc):
        from tqdm import tqdm
        disable = None if args.progress is None else not args.progress
        return tqdm(total=total, desc=desc, file=sys.stderr, disable=disable, leave=False)

    t0 = time.perf_counter()
    try:
        out = run(name, args.output, progress=bar, timeout=args.timeout)
    except DescriptionError as exc:
        print(f"stiffkit report: error: {name}: {exc}", file=sys.stderr)
        return 2
    except ReportError as exc:
        print(f"stiffkit report: error: {name}: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("stiffkit report: interrupted (nothing written)", file=sys.stderr)
        return 130
    print(f"wrote {out['html']} and {out['ipynb']} ({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
