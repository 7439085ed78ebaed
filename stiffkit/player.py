"""Slider panels that respond both in a live kernel and in the static book.

A static HTML page cannot run Python, so a panel renders its figure at build
time over a grid of slider values and the page swaps the precomputed frames as
the reader moves a slider (:func:`player_html`).  In a live kernel the same
panel recomputes on every step (:class:`Panel`).  One call in the notebook does
both: a :class:`Panel` displays a mime bundle that carries

* ``application/vnd.jupyter.widget-view+json`` -- the live ipywidgets view,
  which JupyterLab, Notebook and VS Code prefer, and
* ``text/html`` -- the precomputed player, which the book prefers through
  myst-nb's ``nb_mime_priority_overrides`` (``[html, text/html, 0]``).

Which ``text/html`` is computed (the environment of the *kernel* decides;
:func:`player_mode`):

``STIFFKIT_PANELS=player``
    the full player (the book build sets this).
``STIFFKIT_PANELS=live``
    one frame at the current values (cheap; for viewers without widgets).
unset (``auto``)
    ``live`` when a Jupyter server started the kernel (it sets
    ``JPY_SESSION_NAME``), else ``player`` (nbclient, nbval).

Why not ``matplotlib.animation.Animation.to_jshtml`` (evaluated, matplotlib
3.11): its page links Font Awesome from a CDN (an external request; offline
its buttons are blank), it offers play/loop controls for a time animation
with one unlabelled slider and no value readout, and it holds one slider only.
The player here is ~20 lines of script: labelled ``<input type="range">`` rows
with readouts, frames stored once (identical images shared), optional HTML
numbers per frame.

Several sliders are precomputed one at a time around the defaults (each slider
a row, the others held at their defaults), or as a full grid when the grid is
small (:func:`frame_grid`).  The page states which.

    >>> c = Control("k", "joint stiffness k (N/m)", 2.0, 0.0, 4.0, 1.0)
    >>> c.player_values()
    (0.0, 1.0, 2.0, 3.0, 4.0)
    >>> grid = frame_grid([c, Control("c", "link compliance c (m/N)", 0.5, 0.0, 1.0, 0.5)])
    >>> grid.mode, len(grid.frames)
    ('grid', 15)
"""
from __future__ import annotations

import base64
import dataclasses
import hashlib
import html
import io
import itertools
import json
import math
import os
from typing import Any, Callable, Sequence

import numpy as np

from .errors import InvalidParameterError

__all__ = ["Control", "FrameGrid", "frame_grid", "encode_figure", "player_html", "player_mode",
           "Panel", "PLAYER_DPI", "LIVE_DPI"]

#: resolution of the precomputed frames (dots per inch of the figure size)
PLAYER_DPI = 80
#: resolution of the live image
LIVE_DPI = 90
#: largest full grid (frames) precomputed instead of one slider at a time
GRID_LIMIT = 40


@dataclasses.dataclass(frozen=True)
class Control:
    """One slider (or choice) of a panel.

    Parameters
    ----------
    name : str
        Keyword of the panel's update function.
    label : str
        Full label with units, shown untruncated (``"height h (mm)"``).
    default : float, int, bool or str
        Start value (and the value held while another slider moves in the
        one-at-a-time player).
    min, max, step : float, optional
        Range of a numeric slider (live), inclusive.
    options : sequence, optional
        Values of a choice (a dropdown, or a checkbox for ``(False, True)``);
        then ``min``/``max``/``step`` are ignored.
    fmt : str
        Format of the value readout (``format(value, fmt)``).
    frames : sequence, optional
        Values precomputed for the player; default: at most ``n_frames``
        evenly spaced values on the step grid, the default included.
    n_frames : int
        See ``frames``.
    """

    name: str
    label: str
    default: Any
    min: float | None = None
    max: float | None = None
    step: float | None = None
    options: tuple | None = None
    fmt: str = "g"
    frames: tuple | None = None
    n_frames: int = 9

    def __post_init__(self):
        if self.options is not None:
            if self.default not in self.options:
                raise InvalidParameterError(f"{self.name}.default", self.default,
                                            f"must be one of {tuple(self.options)}")
            return
        if self.min is None or self.max is None or self.step is None:
            raise InvalidParameterError(self.name, (self.min, self.max, self.step),
                                        "a numeric control needs min, max and step")
        if not (self.max > self.min and self.step > 0):
            raise InvalidParameterError(self.name, (self.min, self.max, self.step),
                                        "needs min < max and step > 0")
        if not self.min <= self.default <= self.max:
            raise InvalidParameterError(f"{self.name}.default", self.default,
                                        f"must lie in [{self.min}, {self.max}]")
        if self.n_frames < 2:
            raise InvalidParameterError(f"{self.name}.n_frames", self.n_frames, "must be >= 2")

    @property
    def is_int(self) -> bool:
        """An integer slider: ``min``, ``step`` and ``default`` given as Python ints."""
        return self.options is None and all(isinstance(v, int) and not isinstance(v, bool)
                                            for v in (self.min, self.step, self.default))

    def _snap(self, v: float) -> float:
        k = round((v - self.min) / self.step)
        out = self.min + k * self.step
        out = round(out, 10)
        return int(out) if self.is_int else float(out)

    def player_values(self) -> tuple:
        """Values of this control that the player precomputes (sorted, default included)."""
        if self.options is not None:
            return tuple(self.options)
        if self.frames is not None:
            vals = sorted(set(self.frames) | {self.default})
        else:
            n_steps = int(round((self.max - self.min) / self.step))
            k = np.unique(np.round(np.linspace(0, n_steps, min(self.n_frames, n_steps + 1))).astype(int))
            vals = sorted({self._snap(self.min + i * self.step) for i in k} | {self.default})
        return tuple(vals)

    def readout(self, value: Any) -> str:
        """The value as the reader sees it next to the slider."""
        if isinstance(value, bool):
            return "yes" if value else "no"
        if isinstance(value, str):
            return value
        return format(value, self.fmt)

    def widget(self):
        """The live ipywidgets control, its label shown in full."""
        import ipywidgets as widgets
        style = {"description_width": "initial"}
        layout = widgets.Layout(width="32em")
        if self.options is not None:
            if tuple(self.options) == (False, True):
                return widgets.Checkbox(value=self.default, description=self.label, style=style,
                                        indent=False)
            return widgets.Dropdown(options=list(self.options), value=self.default,
                                    description=self.label, style=style, layout=layout)
        cls = widgets.IntSlider if self.is_int else widgets.FloatSlider
        kw = {} if self.is_int else {"readout_format": self.fmt}
        return cls(value=self.default, min=self.min, max=self.max, step=self.step,
                   description=self.label, style=style, layout=layout,
                   continuous_update=False, **kw)


@dataclasses.dataclass(frozen=True)
class FrameGrid:
    """Which slider settings the player precomputes.

    ``values[i]`` are the player values of control ``i``; ``frames`` the
    settings (tuples of indices into ``values``) in render order; ``mode`` is
    ``"grid"`` (every combination) or ``"one-at-a-time"`` (each control
    varied with the others at their defaults, ``defaults`` the default indices).
    """

    controls: tuple
    values: tuple
    defaults: tuple
    frames: tuple
    mode: str

    def settings(self, frame: Sequence[int]) -> dict:
        """The keyword values of one frame."""
        return {c.name: self.values[i][k] for i, (c, k) in enumerate(zip(self.controls, frame))}


def frame_grid(controls: Sequence[Control], grid_limit: int = GRID_LIMIT) -> FrameGrid:
    """The settings to precompute: a full grid if at most ``grid_limit`` frames, else one at a time.

    Parameters
    ----------
    controls : sequence of Control
    grid_limit : int
        Largest number of frames for which every combination is rendered.

    Returns
    -------
    FrameGrid
    """
    controls = tuple(controls)
    if not controls:
        raise InvalidParameterError("controls", controls, "needs at least one control")
    values = tuple(c.player_values() for c in controls)
    defaults = tuple(v.index(c.default) for c, v in zip(controls, values))
    if math.prod(len(v) for v in values) <= grid_limit:
        frames = tuple(itertools.product(*(range(len(v)) for v in values)))
        return FrameGrid(controls, values, defaults, frames, "grid")
    frames = [defaults]
    for i, v in enumerate(values):
        for k in range(len(v)):
            if k != defaults[i]:
                f = list(defaults)
                f[i] = k
                frames.append(tuple(f))
    return FrameGrid(controls, values, defaults, tuple(frames), "one-at-a-time")


def encode_figure(fig, fmt: str = "png", dpi: float = PLAYER_DPI, quality: int = 80) -> tuple[str, bytes]:
    """A figure as image bytes: ``png`` (256-colour palette), ``png24`` or ``jpeg``.

    Draws the figure once on its Agg canvas at ``dpi`` and encodes the pixel
    buffer with Pillow (no second drawing as ``savefig`` would do).

    Returns
    -------
    mime : str
    data : bytes
    """
    from PIL import Image
    if fmt not in ("png", "png24", "jpeg"):
        raise InvalidParameterError("fmt", fmt, "must be 'png', 'png24' or 'jpeg'")
    old = fig.dpi
    if dpi != old:
        fig.set_dpi(dpi)
    try:
        fig.canvas.draw()
        img = Image.fromarray(np.asarray(fig.canvas.buffer_rgba())).convert("RGB")
    finally:
        if dpi != old:
            fig.set_dpi(old)
    out = io.BytesIO()
    if fmt == "jpeg":
        img.save(out, format="JPEG", quality=quality)
        return "image/jpeg", out.getvalue()
    if fmt == "png":
        img = img.quantize(colors=256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
    img.save(out, format="PNG", compress_level=6 if fmt == "png" else 1)
    return "image/png", out.getvalue()


_PLAYERS = 0

_SCRIPT = """(function(){
var root=document.getElementById(%(id)s), D=%(data)s;
var inputs=root.querySelectorAll('input.skp-range'), outs=root.querySelectorAll('output.skp-value');
var img=root.querySelector('img.skp-frame'), nums=root.querySelector('div.skp-numbers');
function show(moved){
  var idx=[];
  for(var i=0;i<inputs.length;i++){
    if(D.one && i!==moved){inputs[i].value=D.defaults[i];}
    idx.push(parseInt(inputs[i].value,10));
    outs[i].textContent=D.labels[i][idx[i]];
  }
  var f=D.key[idx.join(',')];
  if(f===undefined){return;}
  img.src=D.images[D.frame_image[f]];
  img.setAttribute('data-frame',String(f));
  if(nums){nums.innerHTML=D.numbers[f]||'';}
}
for(var i=0;i<inputs.length;i++){(function(j){
  inputs[j].addEventListener('input',function(){show(j);});})(i);}
})();"""


def player_html(grid: FrameGrid, images: Sequence[tuple[str, bytes]], numbers: Sequence[str] | None = None,
                title: str = "", alt: str = "") -> str:
    """A self-contained HTML player: range inputs swapping precomputed frames.

    Parameters
    ----------
    grid : FrameGrid
        The settings, ``images[k]`` rendered at ``grid.frames[k]``.
    images : sequence of (mime, bytes)
        One image per frame (identical images are stored once).
    numbers : sequence of str, optional
        HTML shown under the image for each frame (already escaped).
    title : str
        Optional heading line.
    alt : str
        Alternative text of the image.

    Returns
    -------
    str
        HTML with inline ``data:`` images and an inline script; no external
        request, no require.js.
    """
    if len(images) != len(grid.frames):
        raise InvalidParameterError("images", len(images), f"must have one image per frame ({len(grid.frames)})")
    if numbers is not None and len(numbers) != len(grid.frames):
        raise InvalidParameterError("numbers", len(numbers), f"must have one entry per frame ({len(grid.frames)})")
    uris, frame_image, seen = [], [], {}
    for mime, data in images:
        h = hashlib.sha1(data).hexdigest()
        if h not in seen:
            seen[h] = len(uris)
            uris.append(f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}")
        frame_image.append(seen[h])
    global _PLAYERS
    _PLAYERS += 1                                          # two identical players on a page get two ids
    pid = f"skp-{hashlib.sha1(''.join(uris).encode()).hexdigest()[:10]}-{_PLAYERS}"
    one = grid.mode == "one-at-a-time"
    data = dict(images=uris, frame_image=frame_image, one=one, defaults=list(grid.defaults),
                key={",".join(map(str, f)): k for k, f in enumerate(grid.frames)},
                labels=[[c.readout(v) for v in vals] for c, vals in zip(grid.controls, grid.values)],
                numbers=list(numbers) if numbers is not None else None)
    n = len(grid.frames)
    how = ("every combination of the slider values" if not one else
           "one slider at a time around the defaults: moving a slider resets the others")
    lines = [f'<div class="stiffkit-player" id="{pid}" style="max-width:100%;margin:0.5em 0">']
    if title:
        lines.append(f'<div style="font-weight:600">{html.escape(title)}</div>')
    lines.append('<p class="skp-mode" style="font-size:0.85em;color:#555;margin:0 0 0.4em">'
                 f'Precomputed: {n} frames ({how}); run the notebook for live recomputation.</p>')
    lines.append('<div class="skp-controls" style="display:grid;grid-template-columns:max-content minmax(8em,14em) '
                 'max-content;gap:0.15em 0.8em;align-items:center;max-width:100%;overflow-x:auto">')
    for i, (c, vals) in enumerate(zip(grid.controls, grid.values)):
        d = grid.defaults[i]
        lines.append(
            f'<label for="{pid}-{i}">{html.escape(c.label)}</label>'
            f'<input class="skp-range" type="range" id="{pid}-{i}" min="0" max="{len(vals) - 1}" step="1" '
            f'value="{d}" aria-label="{html.escape(c.label)}" style="width:100%">'
            f'<output class="skp-value" for="{pid}-{i}">{html.escape(c.readout(vals[d]))}</output>')
    lines.append("</div>")
    f0 = grid.frames.index(grid.defaults)
    lines.append(f'<img class="skp-frame" data-frame="{f0}" src="{uris[frame_image[f0]]}" '
                 f'alt="{html.escape(alt or title or "panel figure")}" style="max-width:100%;height:auto;display:block">')
    if numbers is not None:
        lines.append(f'<div class="skp-numbers" style="font-size:0.9em">{numbers[f0]}</div>')
    lines.append("<script>" + _SCRIPT % {"id": json.dumps(pid), "data": json.dumps(data, separators=(",", ":"))}
                 + "</script>")
    lines.append("</div>")
    return "\n".join(lines)


def player_mode() -> str:
    """``"player"`` or ``"live"``: what a panel puts in its ``text/html`` (see the module docstring)."""
    mode = os.environ.get("STIFFKIT_PANELS", "auto").strip().lower() or "auto"
    if mode not in ("auto", "player", "live"):
        raise InvalidParameterError("STIFFKIT_PANELS", mode, "must be 'auto', 'player' or 'live'")
    if mode == "auto":
        return "live" if os.environ.get("JPY_SESSION_NAME") else "player"
    return mode


def _new_figure(figsize, dpi=LIVE_DPI, layout="constrained"):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=figsize, dpi=dpi, layout=layout)
    FigureCanvasAgg(fig)
    return fig


class Panel:
    """A figure that follows its controls: live in a kernel, precomputed in the book.

    Parameters
    ----------
    view : callable
        ``view(fig)`` builds the axes and artists once in ``fig`` and returns
        an updater ``update(**values) -> str | None`` that changes the
        artists for new control values (and may return HTML numbers shown
        under the figure).
    controls : sequence of Control
    figsize : (float, float)
        Figure size (inch).
    fmt : str
        Frame format of the player (see :func:`encode_figure`).
    grid_limit : int
        See :func:`frame_grid`.
    title : str
        Shown above the player.

    Attributes
    ----------
    widget : ipywidgets.VBox
        Controls, image and mode line; ``children[i]`` is control ``i``.
    fig : matplotlib.figure.Figure
        The one figure reused at every step (not managed by pyplot).
    """

    def __init__(self, view: Callable, controls: Sequence[Control], figsize=(9.0, 4.0), fmt: str = "png",
                 grid_limit: int = GRID_LIMIT, title: str = "", layout: str = "constrained"):
        self.controls = tuple(controls)
        self.fmt = fmt
        self.grid_limit = grid_limit
        self.title = title
        self.fig = _new_figure(figsize, layout=layout)
        self._update = view(self.fig)
        self.numbers = None
        self._state = None                          # the values of the last step (the figure shows them)
        self._live_png = None                       # (values, PNG bytes) of the last live image
        defaults = {c.name: c.default for c in self.controls}
        engine = self.fig.get_layout_engine()
        for k in range(2):                           # lay out the state a step leaves (cleared, redrawn axes)
            self.step(defaults)
            if k == 0 and engine is not None:
                engine.execute(self.fig)            # the first layout pass needs no rendering
            else:
                self.fig.canvas.draw()
        if self.fig.get_layout_engine() is not None:
            self.fig.set_layout_engine("none")      # layout once; no layout pass per step
        self._state = None                           # a step with the layout fixed differs: redo it
        self._player = None
        self._widget = None

    # -- computation ---------------------------------------------------------------
    def step(self, values: dict) -> None:
        """Update the figure's artists for ``values`` (no drawing)."""
        self.numbers = self._update(**values)
        self._state = dict(values)

    def draw(self, values: dict) -> None:
        """One slider step: update and redraw on the Agg canvas (what the benchmark times)."""
        self.step(values)
        self.fig.canvas.draw()

    # -- live ----------------------------------------------------------------------
    @property
    def widget(self):
        if self._widget is None:
            import ipywidgets as widgets
            self._controls = [c.widget() for c in self.controls]
            self._image = widgets.Image(format="png", layout=widgets.Layout(max_width="100%", height="auto"))
            self._numbers = widgets.HTML()
            mode = widgets.HTML('<span style="font-size:0.85em;color:#555">live: each slider step '
                                'recomputes in the kernel</span>')
            self._widget = widgets.VBox([*self._controls, mode, self._image, self._numbers])
            for w in self._controls:
                w.observe(lambda _change: self.update(), names="value")
            self.update()
        return self._widget

    @property
    def children(self):
        return self.widget.children

    @property
    def kwargs(self) -> dict:
        """Current control values (as ``ipywidgets.interactive.kwargs``)."""
        self.widget
        return {c.name: w.value for c, w in zip(self.controls, self._controls)}

    def update(self) -> None:
        """Recompute and redraw for the current control values.

        When the figure already shows these values (after a step with the layout fixed: a step is a
        function of the values alone), only the image is encoded.
        """
        self.widget
        values = self.kwargs
        if values != self._state:
            self.step(values)
        png = encode_figure(self.fig, "png", dpi=LIVE_DPI)[1]
        self._live_png = (dict(values), png)
        self._image.value = png
        self._numbers.value = self.numbers or ""

    # -- static --------------------------------------------------------------------
    def frames(self):
        """Render every frame of the player: ``(grid, images, numbers)``."""
        grid = frame_grid(self.controls, self.grid_limit)
        images, numbers = [], []
        for f in grid.frames:
            self.step(grid.settings(f))
            images.append(encode_figure(self.fig, self.fmt))
            numbers.append(self.numbers or "")
        current = self.kwargs if self._widget is not None else {c.name: c.default for c in self.controls}
        if current != self._state:                   # back to the values the reader sees
            self.step(current)
        return grid, images, (numbers if any(numbers) else None)

    def player(self) -> str:
        """The precomputed player's HTML (computed once)."""
        if self._player is None:
            grid, images, numbers = self.frames()
            self._player = player_html(grid, images, numbers, title=self.title, alt=self.title)
        return self._player

    def snapshot_html(self) -> str:
        """One frame at the current values, for viewers that show neither widgets nor the player.

        The live widget's image when it shows the current values (no second drawing), else a new one.
        """
        if self._live_png is not None and self._live_png[0] == self._state:
            mime, data = "image/png", self._live_png[1]
        else:
            mime, data = encode_figure(self.fig, self.fmt)
        uri = f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"
        return ('<div class="stiffkit-player"><p style="font-size:0.85em;color:#555">Static image at the '
                'current slider values; run the notebook in Jupyter for the live panel.</p>'
                f'<img src="{uri}" alt="{html.escape(self.title or "panel figure")}" style="max-width:100%">'
                f'{self.numbers or ""}</div>')

    def _repr_mimebundle_(self, include=None, exclude=None, **kwargs):
        bundle = dict(self.widget._repr_mimebundle_(include=include, exclude=exclude) or {})
        bundle["text/html"] = self.player() if player_mode() == "player" else self.snapshot_html()
        bundle["text/plain"] = f"<stiffkit panel: {', '.join(c.name for c in self.controls)}>"
        return bundle
