"""The analysis of a report, computed by the command while the kernel boots, and handed to the kernel.

``stiffkit report`` runs on two cores: the kernel boots and imports on one
(about a second) while the command checks the description on the other, and
then waited.  Instead, the command now also runs the report's analysis
(:func:`stiffkit.report.analysis.planar`, ``spatial`` or ``puu3``: the same
function, on the same normalised description, in the same environment) and
writes its result to a private temporary file; the kernel is started with
that file's path in :data:`ENV`.  When the notebook's analysis cell calls the
function, the function returns the handed-over result if it was computed for
this very description by this very version of stiffkit (:func:`key`), and
computes it itself otherwise.

So the notebook's code is unchanged, and a saved report notebook re-run in
Jupyter (no :data:`ENV`) computes everything itself, with the same numbers.
The command deletes the file (and its folder) before it returns or raises.

>>> import os, tempfile
>>> desc = {"kind": "planar", "name": "demo"}
>>> path = os.path.join(tempfile.mkdtemp(), "analysis.pickle")
>>> write(path, "planar", desc, {"kind": "planar", "answer": 42})
>>> os.environ[ENV] = path
>>> received("planar", {"name": "demo", "kind": "planar"})     # the same description: handed over
{'kind': 'planar', 'answer': 42}
>>> received("planar", {"kind": "planar", "name": "other"}) is None   # another description: computed
True
>>> del os.environ[ENV]
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
import pickle
from typing import Any, Callable

__all__ = ["ENV", "key", "write", "received", "handed_over"]

#: the environment variable of the report's kernel that names the handed-over file
ENV = "STIFFKIT_REPORT_HANDOVER"


def key(kind: str, desc: dict) -> str:
    """What a result was computed for: sha256 of the version of stiffkit, the kind and the description.

    The description is taken as canonical JSON (sorted keys), which is how the
    kernel receives it (the report's parameters cell), so both sides agree.
    """
    from .. import __version__
    text = json.dumps([__version__, kind, desc], sort_keys=True, ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def write(path: str | os.PathLike, kind: str, desc: dict, result: Any) -> None:
    """Write ``result`` of the analysis of ``kind`` on ``desc`` to ``path`` (for the kernel to receive)."""
    with open(path, "wb") as f:
        pickle.dump({"key": key(kind, desc), "result": result}, f, protocol=pickle.HIGHEST_PROTOCOL)


def received(kind: str, desc: dict) -> Any:
    """The handed-over result of the analysis of ``kind`` on ``desc``, or None (then compute it).

    None when :data:`ENV` is not set (a notebook re-run by hand), names no
    readable file, or the file was computed for another description or
    version.
    """
    path = os.environ.get(ENV)
    if not path:
        return None
    try:
        with open(path, "rb") as f:
            got = pickle.load(f)
    except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError, TypeError, ValueError):
        return None
    if not isinstance(got, dict) or got.get("key") != key(kind, desc):
        return None
    return got.get("result")


def handed_over(kind: str) -> Callable:
    """Decorator of an analysis ``f(model, desc, ...)``: the handed-over result when there is one."""
    def wrap(f: Callable) -> Callable:
        @functools.wraps(f)
        def g(model: Any, desc: dict, *args: Any, **kwargs: Any) -> Any:
            got = received(kind, desc)
            return got if got is not None else f(model, desc, *args, **kwargs)
        return g
    return wrap
