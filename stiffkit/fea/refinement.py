"""Mesh-refinement study of the continuum model and its cached result.

The full study (five cases of Nagai & Liu Table I, up to 32 elements across
the link height) takes minutes, so the chapter reads a small cached copy,
``stiffkit/fea/data/nagai_liu_refinement.json``, written by
``benchmarks/bench_fea_refinement.py --write-cache``.  Regenerate it with::

    .venv/bin/python benchmarks/bench_fea_refinement.py --write-cache

and ``tests/test_fea_refinement_cache.py`` checks it against a fresh coarse run.
"""
from __future__ import annotations

import json
import platform
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from .continuum import solve_continuum

__all__ = ["CACHE_PATH", "refinement_study", "save_refinement", "load_refinement"]

#: Where the cached refinement study lives (inside the package, so the book finds it).
CACHE_PATH = Path(__file__).with_name("data") / "nagai_liu_refinement.json"


def refinement_study(mechanism: Any, levels: Sequence[int] = (2, 4, 8, 16, 32),
                     progress: Any = None, **kwargs: Any) -> dict:
    """Solve the continuum model on successively finer meshes.

    Parameters
    ----------
    mechanism : stiffkit.planar.Mechanism
    levels : sequence of int
        ``n_thick`` values (elements across the link height), increasing.
    progress : tqdm-like, optional
        Called as ``progress.update(1)`` after each mesh.
    **kwargs
        Passed to :func:`~stiffkit.fea.continuum.solve_continuum`.

    Returns
    -------
    dict
        ``n_thick``, ``ndofs``, ``n_elements``, ``seconds`` (lists) and
        ``compliance``, ``compliance_boundary`` (lists of 3x3 nested lists,
        SI units), and the ``relative_change`` between the two finest meshes
        (max over entries of ``|C_fine - C_prev| / |C_fine|``).
    """
    out: dict[str, list] = {k: [] for k in ("n_thick", "ndofs", "n_elements", "seconds",
                                            "compliance", "compliance_boundary")}
    for n in levels:
        r = solve_continuum(mechanism, n_thick=n, **kwargs)
        out["n_thick"].append(int(n))
        out["ndofs"].append(int(r.ndofs))
        out["n_elements"].append(int(r.n_elements))
        out["seconds"].append(float(r.seconds))
        out["compliance"].append(r.compliance.tolist())
        out["compliance_boundary"].append(r.compliance_boundary.tolist())
        if progress is not None:
            progress.update(1)
    if len(levels) >= 2:
        a, b = np.array(out["compliance"][-2]), np.array(out["compliance"][-1])
        nz = np.abs(b) > 1e-9 * np.abs(b).max()
        out["relative_change"] = float(np.max(np.abs(a - b)[nz] / np.abs(b)[nz]))
    return out


def save_refinement(studies: dict[str, dict], params: dict, path: Path | str = CACHE_PATH) -> Path:
    """Write ``{case: study}`` and the model parameters as JSON."""
    import scipy
    import skfem

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    meta = dict(params=params, numpy=np.__version__, scipy=scipy.__version__,
                skfem=getattr(skfem, "__version__", "?"), python=platform.python_version(),
                regenerate="python benchmarks/bench_fea_refinement.py --write-cache")
    path.write_text(json.dumps(dict(meta=meta, cases=studies), indent=1))
    return path


def load_refinement(path: Path | str = CACHE_PATH) -> dict:
    """Read the cached study; matrices come back as ndarrays of shape (levels, 3, 3)."""
    data = json.loads(Path(path).read_text())
    for study in data["cases"].values():
        for k in ("compliance", "compliance_boundary"):
            study[k] = np.array(study[k], float)
    return data
