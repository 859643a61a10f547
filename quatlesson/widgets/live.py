"""Fast live pictures: a widget's figure redrawn on every slider step, the same pixels faster.

Most of the time matplotlib takes to draw a frame of a widget view goes into what does not
move: the figure's background, the 3D panes and grid, the ticks and their labels. A
:class:`LivePicture` draws those once, keeps the pixels, and on each later frame pastes them
back and draws only the rest (the F, the arrows, the title...). This is matplotlib's
"blitting", done so that the frame has exactly the pixels a full draw would give:

* In 3D axes the panes, grid, ticks and labels are always drawn first, before every other
  artist, so drawing them once and the rest on top changes nothing.
* In 2D axes the x and y axes (grid, ticks, labels) are drawn in zorder among the other
  artists; they are kept only when every other artist of the axes comes after them.
  Otherwise (e.g. bars drawn under the grid) the whole figure is drawn each time.

The kept background is drawn again whenever something it shows may have changed: the
figure's size or resolution, an axes' position, its limits, its ticks or its 3D view angle.

Only the live picture of a widget uses this: still pictures (``figure_png``, the inline
figures stored in the notebooks) are drawn in full, as before.
"""

from __future__ import annotations

import io
from collections.abc import Iterable, Iterator
from contextlib import contextmanager

from matplotlib.artist import Artist
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import Axes3D
from PIL import Image

from quatlesson.plotting import figure_png


@contextmanager
def _hidden(artists: Iterable[Artist]) -> Iterator[None]:
    """Leave ``artists`` out of the drawing for a moment.

    The private flag is set, not ``set_visible``: that would mark the figure as changed,
    and under an interactive backend a changed figure can ask for a full redraw.
    """
    saved = [(artist, artist._visible) for artist in artists]
    for artist, _ in saved:
        artist._visible = False
    try:
        yield
    finally:
        for artist, visible in saved:
            artist._visible = visible


@contextmanager
def _without_3d_axes(figure: Figure) -> Iterator[None]:
    """Leave out the panes, grids, ticks and labels of every 3D axes for a moment."""
    axes = [ax for ax in figure.axes if isinstance(ax, Axes3D)]
    saved = [ax._axis3don for ax in axes]
    for ax in axes:
        ax._axis3don = False
    try:
        yield
    finally:
        for ax, shown in zip(axes, saved):
            ax._axis3don = shown


@contextmanager
def _axes_measured(boxes: dict) -> Iterator[None]:
    """Answer each axis's ``get_tightbbox`` with the box measured with the background.

    Placing a title measures the x and y axes (in 3D, every tick label of them): the same
    work with the same answer as long as the background is kept, i.e. the axes unchanged.
    """
    for axis, box in boxes.items():
        axis.get_tightbbox = lambda *args, box=box, **kwargs: box
    try:
        yield
    finally:
        for axis in boxes:
            del axis.get_tightbbox


def background_key(figure: Figure) -> tuple:
    """Everything the kept background depends on: when it changes, the background is redrawn.

    Examples
    --------
    >>> from quatlesson.plotting import plane_axes
    >>> ax = plane_axes(limit=2)
    >>> key = background_key(ax.figure)
    >>> ax.set_xlim(-3, 3)
    (-3.0, 3.0)
    >>> background_key(ax.figure) == key
    False
    """
    key: list = [tuple(figure.get_size_inches()), figure.dpi]
    for ax in figure.axes:
        key.append(tuple(ax.get_position().bounds))
        key.append(tuple(ax.viewLim.bounds))
        if isinstance(ax, Axes3D):
            key.append((*ax.get_w_lims(), ax.elev, ax.azim, ax.roll))
        for axis in ax._axis_map.values():
            key.append((axis.get_visible(), axis.label.get_text(), *axis.get_majorticklocs()))
    return tuple(key)


def static_artists(figure: Figure) -> list[Artist] | None:
    """The artists drawn once and kept, or None when keeping them would change the picture.

    They are the figure's and each axes' background patch and, for 2D axes, the x and y
    axes, provided every other artist of those axes is drawn after them (a higher zorder).
    (The 3D axes' panes, grids and ticks are kept too: see :func:`_without_3d_axes`.)

    Examples
    --------
    >>> from quatlesson.plotting import plane_axes
    >>> ax = plane_axes()
    >>> ax.xaxis in static_artists(ax.figure)
    True
    >>> _ = ax.bar([0], [1], zorder=0)  # a bar under the grid: nothing can be kept
    >>> static_artists(ax.figure) is None
    True
    """
    kept: list[Artist] = [figure.patch]
    for ax in figure.axes:
        kept.append(ax.patch)
        if isinstance(ax, Axes3D):
            continue
        axes_objects = list(ax._axis_map.values())
        lowest_axis = max(axis.get_zorder() for axis in axes_objects)
        others = [
            artist
            for artist in ax.get_children()
            if artist is not ax.patch and artist not in axes_objects and artist.get_visible()
        ]
        if any(artist.get_zorder() <= lowest_axis for artist in others):
            return None
        kept.extend(axes_objects)
    return kept


def encode_png(rgba: memoryview, size: tuple[int, int]) -> bytes:
    """RGBA pixels as PNG bytes, lightly compressed (fast to make, small enough to send).

    Examples
    --------
    >>> encode_png(memoryview(bytes(4 * 2 * 3)), (2, 3))[:4]
    b'\\x89PNG'
    """
    buffer = io.BytesIO()
    Image.frombuffer("RGBA", size, rgba, "raw", "RGBA", 0, 1).save(
        buffer, format="png", compress_level=1
    )
    return buffer.getvalue()


#: How Pillow saves live pictures as JPEG (see :func:`encode_jpeg`).
JPEG_OPTIONS = {"quality": 95, "subsampling": 0}


def encode_jpeg(rgba: memoryview, size: tuple[int, int]) -> bytes:
    """RGBA pixels of an opaque picture as JPEG bytes, at a quality where no change shows.

    Quality 95 with full colour resolution (4:4:4): on the course's figures a pixel's
    colour differs from the original by a third of a level in 255 on average, and lines
    and text stay sharp. It is made in a tenth of the time of a PNG.

    Examples
    --------
    >>> encode_jpeg(memoryview(bytes(4 * 2 * 3)), (2, 3))[:2]
    b'\\xff\\xd8'
    """
    buffer = io.BytesIO()
    Image.frombuffer("RGBA", size, rgba, "raw", "RGBA", 0, 1).convert("RGB").save(
        buffer, format="jpeg", **JPEG_OPTIONS
    )
    return buffer.getvalue()


class LivePicture:
    """Draws ``figure`` as PNG on every call, keeping what does not move between calls.

    Parameters
    ----------
    figure : Figure
        The figure of a widget view, with an Agg canvas (``%matplotlib inline``).
    dpi : float
        The resolution of the pictures. When it is not the figure's own, or the canvas is
        not Agg's, every picture is drawn in full with :func:`~quatlesson.plotting.figure_png`.

    Attributes
    ----------
    full_draws, kept_draws : int
        How many pictures were drawn in full, and how many on a kept background.

    Examples
    --------
    >>> from quatlesson.widgets.plane import plane_frame
    >>> view = plane_frame(0)
    >>> live = LivePicture(view.figure, dpi=100)
    >>> for angle in (0.1, 0.2, 0.3):
    ...     view.update(angle)
    ...     png = live.png()
    >>> png[:4], live.full_draws, live.kept_draws
    (b'\\x89PNG', 1, 2)
    >>> view.close()
    """

    def __init__(self, figure: Figure, dpi: float) -> None:
        self.figure = figure
        self.dpi = dpi
        self.full_draws = 0
        self.kept_draws = 0
        self._key: tuple | None = None
        self._background = None
        self._axis_boxes: dict = {}

    def png(self) -> bytes:
        """The figure as it is now, as PNG bytes (the pixels of a full draw)."""
        canvas = self.figure.canvas
        if not isinstance(canvas, FigureCanvasAgg) or self.figure.dpi != self.dpi:
            return figure_png(self.figure, dpi=self.dpi)
        self.draw()
        return encode_png(canvas.buffer_rgba(), canvas.get_width_height())

    def jpeg(self) -> bytes:
        """The figure as it is now, as JPEG bytes: what a widget shows while a slider moves.

        The pixels of a full draw, saved as JPEG (see :func:`encode_jpeg`); a figure that
        is not opaque, whose alpha JPEG cannot keep, is saved as PNG.
        """
        canvas = self.figure.canvas
        if to_rgba(self.figure.get_facecolor())[3] < 1:
            return self.png()
        if not isinstance(canvas, FigureCanvasAgg) or self.figure.dpi != self.dpi:
            buffer = io.BytesIO()
            self.figure.savefig(buffer, format="jpeg", dpi=self.dpi, pil_kwargs=JPEG_OPTIONS)
            return buffer.getvalue()
        self.draw()
        return encode_jpeg(canvas.buffer_rgba(), canvas.get_width_height())

    def draw(self) -> None:
        """Draw the figure as it is now into its (Agg) canvas, on the kept background."""
        canvas = self.figure.canvas
        kept = static_artists(self.figure)
        usable = kept is not None and self.figure.get_layout_engine() is None
        key = background_key(self.figure) if usable else None
        if not usable or key != self._key:
            # Something the background shows has changed: draw in full, and keep the
            # background from the next picture on, if the key stays the same.
            self._key, self._background = key, None
            FigureCanvasAgg.draw(canvas)  # Agg's own: no picture sent by a widget canvas
            self.full_draws += 1
            return
        renderer = canvas.get_renderer()
        if self._background is None:
            self._background = self._draw_background(renderer, kept)
            self._axis_boxes = {
                axis: axis.get_tightbbox(renderer)
                for ax in self.figure.axes
                for axis in (ax.xaxis, ax.yaxis)
            }
        renderer.restore_region(self._background)
        with _hidden(kept), _without_3d_axes(self.figure), _axes_measured(self._axis_boxes):
            self._draw_moving(renderer)
        self.kept_draws += 1

    def send_to_widget_canvas(self) -> None:
        """Under ``%matplotlib widget``: draw now and send the picture to ipympl's canvas.

        ``canvas.draw_idle()`` would instead ask the browser to ask the kernel for a
        drawing: one more round trip on every slider step.
        """
        canvas = self.figure.canvas
        canvas._png_is_old = True  # tells matplotlib's web canvas to send this picture
        self.draw()
        canvas.manager.refresh_all()

    def _draw_moving(self, renderer) -> None:
        """Draw the figure's artists in the order ``Figure.draw`` does, without its set-up.

        ``Figure.draw`` first lays out every axes and asks each of their children whether
        it is an axes too; nothing of that has changed since the background was drawn.
        """
        artists = [
            artist
            for artist in self.figure.get_children()
            if artist is not self.figure.patch and not artist.get_animated()
        ]
        for artist in sorted(artists, key=lambda artist: artist.get_zorder()):
            artist.draw(renderer)
        self.figure.stale = False

    def _draw_background(self, renderer, kept: list[Artist]):
        """Draw only the kept artists (and the 3D panes and ticks); return their pixels."""
        moving = [
            artist
            for ax in self.figure.axes
            for artist in ax.get_children()
            if artist not in kept and artist not in ax._axis_map.values()
        ]
        moving += [artist for artist in self.figure.get_children() if artist not in kept]
        moving = [artist for artist in moving if artist not in self.figure.axes]
        renderer.clear()
        with _hidden(moving):
            self.figure.draw(renderer)
        return renderer.copy_from_bbox(self.figure.bbox)
