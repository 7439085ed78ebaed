"""The browser check (tools/browser/check.mjs) fails each bad fixture page on its rule and passes the good ones.

The fixtures are small HTML pages under tools/browser/fixtures/: ``good/`` (every rule must accept them) and
``bad/`` (each names the rules it breaks in its first comment, ``expected violations: ...``). They are copied
to a temporary site with ``_static`` pointing at web-assets/ (MathJax and the widget manager), a page with
this checkout's own path and a player over the frame budget join the bad ones, and a page with a real
``stiffkit.player`` player joins the good ones. Both sites are checked in one run of check.mjs (one browser,
no screenshots; two pages at a time, as for the book: more did not pay on the 2-core machine under load).
Needs Chromium (``make browser-deps``); skipped only when it is absent.
"""
from __future__ import annotations

import io
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BROWSER = ROOT / "tools" / "browser"
FIXTURES = BROWSER / "fixtures"
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))

pytestmark = pytest.mark.skipif(not CHROMIUM.exists(), reason=f"no Chromium at {CHROMIUM}: `make browser-deps` installs it")


def _expected(page: Path) -> set[str]:
    m = re.search(r"expected violations: (.*?)\s*-->", page.read_text())
    assert m, f"{page} does not say which rules it breaks"
    return set(m.group(1).split())


BAD = sorted(p.relative_to(FIXTURES / "bad").as_posix() for p in (FIXTURES / "bad").rglob("*.html"))
GOOD = sorted(p.relative_to(FIXTURES / "good").as_posix() for p in (FIXTURES / "good").rglob("*.html"))


def _png(rgb) -> bytes:
    from PIL import Image

    out = io.BytesIO()
    Image.new("RGB", (40, 20), rgb).save(out, format="PNG")
    return out.getvalue()


def _player_page() -> str:
    """A page with the real precomputed player of stiffkit.player (five frames, five colours)."""
    from stiffkit.player import Control, frame_grid, player_html

    grid = frame_grid([Control("k", "joint stiffness k (N/m)", 2.0, 0.0, 4.0, 1.0)])
    images = [("image/png", _png((50 * i, 0, 255 - 50 * i))) for i in range(len(grid.frames))]
    html = player_html(grid, images, title="a fixture panel")
    return ('<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>player</title></head><body><main>'
            '<article class="bd-article" style="width:700px"><section><h1>A stiffkit.player panel</h1>'
            f'<div class="cell"><div class="cell_output">{html}</div></div></section></article></main></body></html>')


def _budget_page() -> str:
    """A real player whose frames weigh more than the 3 MB a page may carry (four noise images)."""
    import numpy as np
    from PIL import Image
    from stiffkit.player import Control, frame_grid, player_html

    grid = frame_grid([Control("k", "joint stiffness k (N/m)", 1.0, 0.0, 3.0, 1.0)])
    rng = np.random.default_rng(0)
    images = []
    for _ in grid.frames:
        out = io.BytesIO()
        Image.fromarray(rng.integers(0, 256, (420, 620, 3), dtype=np.uint8)).save(out, format="PNG", compress_level=1)
        images.append(("image/png", out.getvalue()))
    html = player_html(grid, images, title="a panel over its budget")
    return ('<!DOCTYPE html><!-- expected violations: budget --><html lang="en"><head><meta charset="utf-8">'
            '<title>budget</title></head><body><main><article class="bd-article" style="width:700px"><section>'
            f'<h1>Too many frames</h1><div class="cell"><div class="cell_output">{html}</div></div></section>'
            '</article></main></body></html>')


@pytest.fixture(scope="module")
def sites(tmp_path_factory):
    """Both fixture sites checked in one run of check.mjs (its batch mode: one browser, no screenshots)."""
    assert (ROOT / "web-assets" / "mathjax").is_dir(), "web-assets missing: run `make assets`"
    assert (BROWSER / "node_modules" / "playwright-core").is_dir(), "playwright-core missing: run `make browser-deps`"
    tmp = tmp_path_factory.mktemp("browser-check")
    site = tmp / "site"
    site.mkdir()
    (site / "_static").symlink_to(ROOT / "web-assets", target_is_directory=True)
    for kind in ("good", "bad"):
        shutil.copytree(FIXTURES / kind, site / kind)
        (site / kind / "_static").symlink_to(ROOT / "web-assets", target_is_directory=True)
    # this checkout's own folder in a page (the build-folder case of the path rule)
    (site / "bad" / "path-build.html").write_text(
        "<!DOCTYPE html><!-- expected violations: path --><html><head><title>b</title></head><body><main>"
        f'<article class="bd-article"><p>File {ROOT}/stiffkit/fea/continuum.py:431 was read.</p></article></main>'
        "</body></html>")
    (site / "bad" / "budget-over.html").write_text(_budget_page())
    (site / "good" / "player.html").write_text(_player_page())
    out = tmp / "report.json"
    proc = subprocess.run(["node", str(BROWSER / "check.mjs"), str(site), "--no-screenshots",
                           "--chapters", "good/notebooks/,bad/notebooks/", "--json", str(out)],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert out.exists(), f"check.mjs wrote no report:\n{proc.stdout}\n{proc.stderr}"
    report = json.loads(out.read_text())
    return {"proc": proc,
            "good": {k.split("/", 1)[1]: v for k, v in report.items() if k.startswith("good/")},
            "bad": {k.split("/", 1)[1]: v for k, v in report.items() if k.startswith("bad/")}}


def test_good_pages_pass(sites):
    report = sites["good"]
    assert set(report) == set(GOOD) | {"player.html"}
    assert all(v == [] for v in report.values()), report
    ok = [line.split()[1] for line in sites["proc"].stdout.splitlines() if line.startswith("ok")]
    assert sorted(ok) == sorted(f"good/{p}:" for p in report)          # printed as passed


def test_the_slider_rule_moved_the_good_players(sites):
    lines = [line for line in sites["proc"].stdout.splitlines() if line.startswith("ok")]
    assert len(lines) == len(GOOD) + 1
    for line in lines:
        assert "moved: player slider" in line, line


def test_a_failing_page_fails_the_run(sites):
    assert sites["proc"].returncode == 1
    assert f"{len(GOOD) + 1} passed, {len(BAD) + 2} failed" in sites["proc"].stdout


@pytest.mark.parametrize("page", BAD + ["path-build.html", "budget-over.html"])
def test_bad_page_fails_on_its_rule(sites, page):
    proc, report = sites["proc"], sites["bad"]
    expected = {"path"} if page == "path-build.html" else {"budget"} if page == "budget-over.html" else \
        _expected(FIXTURES / "bad" / page)
    found = {v["rule"] for v in report[page]}
    assert found == expected, f"{page}: {report[page]}"
    # the check prints every violation under its page, with the offending text
    block = proc.stdout.split(f"FAIL bad/{page}:", 1)[1].split("\nFAIL ", 1)[0].split("\nok ", 1)[0]
    for v in report[page]:
        assert f"[{v['rule']}] {v['text']}" in block


@pytest.mark.parametrize("page, text", [
    ("raw-markdown-prose.html", "| entry | computed | printed |"),
    ("raw-math-dollar.html", "$K_{xx}/K_0$"),
    ("traceback-ipython.html", "----> 1"),
    ("path-tmp.html", "/tmp/tmpab12cd/report.html"),
    ("path-build.html", str(ROOT)),
    ("slider-dead-player.html", "moved from 2 to 3 and 4"),
    ("slider-dead-ipywidgets.html", "moved from 3"),
    ("notebooks/no-summary.html", "4.1 The model | 4.2 Exercises"),
    ("overflow-truncated-label.html", "cut off"),
    ("budget-over.html", "MB of frames, more than the 3.00 MB"),
])
def test_violation_names_the_offending_text(sites, page, text):
    report = sites["bad"]
    assert any(text in v["text"] for v in report[page]), report[page]
