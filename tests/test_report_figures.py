"""report.figures.png_once: the tight crop of savefig, from one drawing (and savefig where it cannot be)."""
from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

from stiffkit.report.figures import png_once  # noqa: E402


def _tight(fig) -> Image.Image:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight", dpi=fig.dpi)
    return Image.open(io.BytesIO(buf.getvalue()))


def _figure(legend_outside: bool):
    fig = plt.figure(figsize=(6, 4), dpi=100)
    ax = fig.add_axes((0.15, 0.15, 0.5, 0.7))
    ax.plot([0, 1], [0, 1], label="a line with a long label")
    ax.set(xlabel="x (m)", ylabel="y (m)", title="title")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0) if not legend_outside else (1.6, 1.0))
    return fig


def test_one_drawing_gives_the_tight_crop():
    fig = _figure(legend_outside=False)
    once = Image.open(io.BytesIO(png_once(fig)))
    tight = _tight(fig)
    assert abs(once.size[0] - tight.size[0]) <= 2 and abs(once.size[1] - tight.size[1]) <= 2
    a = np.asarray(once.convert("L"), float)[:tight.size[1] - 2, :tight.size[0] - 2]
    b = np.asarray(tight.convert("L"), float)[:a.shape[0], :a.shape[1]]
    assert a.shape == b.shape and (a < 128).sum() > 0
    # the same drawing, at most a pixel apart: the dark pixels' centres agree within 1.5 px
    ca = np.argwhere(a < 128).mean(axis=0)
    cb = np.argwhere(b < 128).mean(axis=0)
    assert np.abs(ca - cb).max() < 1.5
    plt.close(fig)


def test_a_legend_past_the_canvas_goes_through_savefig():
    fig = _figure(legend_outside=True)        # the legend reaches past the right edge of the canvas
    once = Image.open(io.BytesIO(png_once(fig)))
    assert once.size == _tight(fig).size and once.size[0] > 600
    plt.close(fig)
