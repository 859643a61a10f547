"""The live pictures of widget views (quatlesson/widgets/live.py): faster, the same pixels.

A LivePicture keeps the background of a figure (panes, grid, ticks, labels) and draws only
the rest on each slider step. These tests check, without a browser, that every frame it
makes has exactly the pixels of a full draw (``figure_png``), for every kind of view of the
course; that it really keeps the background (the fast path is taken); that it draws the
background again when what it shows changes; and that it leaves the figure as it found it,
so a still picture drawn afterwards is the same as one drawn from a fresh view.
"""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PIL import Image  # noqa: E402

from quatlesson.plotting import figure_png, plane_axes  # noqa: E402
from quatlesson.widgets import PICTURE_DPI, picture_widget, plane_frame, products_frame  # noqa: E402
from quatlesson.widgets.animation import path_frame, step_angle_frame  # noqa: E402
from quatlesson.widgets.composition import composition_frame  # noqa: E402
from quatlesson.widgets.gimbal import gimbal_frame  # noqa: E402
from quatlesson.widgets.live import LivePicture, background_key, static_artists  # noqa: E402
from quatlesson.widgets.rotation import reading_frame, rotation_frame  # noqa: E402
from quatlesson.widgets.vectors import dot_cross_frame  # noqa: E402

# (name, the view's frame function, the values of four steps of its sliders)
VIEWS = [
    ("plane", lambda: plane_frame(0, degrees=True), [{"angle": a} for a in (10, 95, -170, 30)]),
    ("dot and cross", lambda: dot_cross_frame(0), [{"angle": a} for a in (20, 90, 135, 170)]),
    (
        "axis-angle",
        lambda: rotation_frame(30, 20, 0),
        [{"azimuth": 30, "elevation": e, "angle": a} for e, a in ((20, 45), (60, -90), (0, 300))],
    ),
    (
        "reading",
        lambda: reading_frame(1, 0, 0, 0),
        [{"w": w, "x": 0.1, "y": 0.5, "z": 0.2} for w in (1.0, 0.3, -0.4)],
    ),
    (
        "composition (two 3D panels)",
        lambda: composition_frame("x", 90, "y", 0),
        [{"axis1": "x", "angle1": 90, "axis2": "y", "angle2": a} for a in (30, 90, -120)],
    ),
    ("step angle", lambda: step_angle_frame(0), [{"frame": n} for n in (1, 9, 18, 36)]),
    (
        "path",
        lambda: path_frame("slerp", 0),
        [{"method": m, "frame": n} for m, n in (("slerp", 5), ("Euler angles", 25), ("slerp", 50))],
    ),
    (
        "gimbal",
        lambda: gimbal_frame(0, 90, 0),
        [{"yaw": y, "pitch": 90, "roll": 0} for y in (10, 45)],
    ),
    (
        "products (bars under the grid: drawn in full)",
        lambda: products_frame((1, 2, 0, 0), (3, 0, 4, 0)),
        [{"p": (1, n, 0, 0), "q": (3, 0, 4, 1)} for n in (0, 3, 3)],
    ),
]


def pixels(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))


@pytest.mark.parametrize("name, make, steps", VIEWS, ids=[view[0] for view in VIEWS])
def test_every_live_frame_has_the_pixels_of_a_full_draw(name, make, steps):
    """...and after the first one, each is drawn on the kept background (but products')."""
    view = make()
    live = LivePicture(view.figure, dpi=PICTURE_DPI)
    live.png()
    for values in steps:
        view.update(**values)
        fast = pixels(live.png())
        full = pixels(figure_png(view.figure, dpi=PICTURE_DPI))
        assert fast.shape == full.shape
        different = int((fast != full).any(axis=2).sum())
        assert different == 0, f"{name} at {values}: {different} pixels differ from a full draw"
    kept = 0 if name.startswith("products") else len(steps)
    assert (live.full_draws, live.kept_draws) == (1 + len(steps) - kept, kept)
    view.close()


def test_a_view_leaves_its_figure_as_it_found_it():
    """After live pictures, a still picture of the frame is the one a fresh view gives."""
    view = rotation_frame(30, 20, 0)
    live = LivePicture(view.figure, dpi=PICTURE_DPI)
    for angle in (10, 20, 120):
        view.update(30, 20, angle)
        live.png()
    after_live = pixels(figure_png(view.figure, dpi=PICTURE_DPI))
    fresh = rotation_frame(30, 20, 120)
    assert np.array_equal(after_live, pixels(figure_png(fresh.figure, dpi=PICTURE_DPI)))
    # The same artists shown as in the fresh view (the F's "front"/"back" labels depend on
    # the angle): none left hidden by the live pictures.
    shown = [artist.get_visible() for artist in fresh.ax.get_children()]
    assert [artist.get_visible() for artist in view.ax.get_children()] == shown
    assert view.ax._axis3don and view.ax.patch.get_visible()
    view.close()
    fresh.close()


def test_new_limits_draw_the_background_again():
    view = plane_frame(0, degrees=True)
    live = LivePicture(view.figure, dpi=PICTURE_DPI)
    live.png()
    view.update(40)
    live.png()
    view.ax.set_xlim(-2, 2)
    changed = pixels(live.png())
    assert live.full_draws == 2
    assert np.array_equal(changed, pixels(figure_png(view.figure, dpi=PICTURE_DPI)))
    view.close()


def test_the_key_follows_the_3d_view_angle():
    view = rotation_frame(30, 20, 0)
    key = background_key(view.figure)
    view.ax.view_init(elev=10, azim=40)
    assert background_key(view.figure) != key
    view.close()


def test_nothing_is_kept_when_an_artist_is_drawn_under_the_grid():
    ax = plane_axes()
    assert static_artists(ax.figure) is not None
    ax.bar([0], [1], zorder=0)
    assert static_artists(ax.figure) is None
    plt.close(ax.figure)


def test_another_resolution_is_drawn_in_full():
    view = plane_frame(0, degrees=True)
    live = LivePicture(view.figure, dpi=50)
    for angle in (10, 20):
        view.update(angle)
        assert np.array_equal(pixels(live.png()), pixels(figure_png(view.figure, dpi=50)))
    assert live.kept_draws == 0
    view.close()


def test_the_widget_picture_is_refreshed_by_its_live_picture():
    view = plane_frame(0, degrees=True)
    picture = picture_widget(view.figure)
    assert picture.live.figure is view.figure
    view.close()


class RecordingManager:
    """Stands in for ipympl's figure manager: records when a picture is sent."""

    def __init__(self, canvas):
        self.canvas = canvas
        self.sent = []

    def refresh_all(self):
        self.sent.append((self.canvas._png_is_old, bytes(self.canvas.buffer_rgba())))


def test_a_widget_canvas_is_sent_its_picture_at_once():
    """Under %matplotlib widget the picture is drawn and sent now, not asked for by the page."""
    view = rotation_frame(30, 20, 0)
    canvas = view.figure.canvas
    canvas.manager = RecordingManager(canvas)
    live = LivePicture(view.figure, dpi=view.figure.dpi)
    for angle in (10, 60):
        view.update(30, 20, angle)
        live.send_to_widget_canvas()
    assert len(canvas.manager.sent) == 2 and live.kept_draws == 1
    png_is_old, sent = canvas.manager.sent[-1]
    full = pixels(figure_png(view.figure, dpi=view.figure.dpi))
    assert png_is_old and sent == full.tobytes()
    view.close()


@pytest.mark.parametrize("name, make, steps", VIEWS, ids=[view[0] for view in VIEWS])
def test_a_live_jpeg_looks_like_the_full_draw(name, make, steps):
    """No change a student could see: a third of a level in 255 on average, no pixel far off."""
    view = make()
    live = LivePicture(view.figure, dpi=PICTURE_DPI)
    for values in steps:
        view.update(**values)
        fast = np.asarray(Image.open(io.BytesIO(live.jpeg())).convert("RGB"), dtype=int)
        full = pixels(figure_png(view.figure, dpi=PICTURE_DPI))[:, :, :3].astype(int)
        difference = np.abs(fast - full)
        assert difference.mean() < 0.6, f"{name} at {values}: mean {difference.mean():.2f}"
        assert difference.max() < 48, f"{name} at {values}: max {difference.max()}"
    view.close()


def test_a_jpeg_at_another_resolution_is_drawn_in_full():
    view = plane_frame(30, degrees=True)
    jpeg = LivePicture(view.figure, dpi=50).jpeg()
    assert jpeg[:2] == b"\xff\xd8" and Image.open(io.BytesIO(jpeg)).size == (225, 225)
    view.close()


def test_a_see_through_figure_stays_png():
    view = plane_frame(30, degrees=True)
    view.figure.set_facecolor((1, 1, 1, 0))
    assert LivePicture(view.figure, dpi=PICTURE_DPI).jpeg()[:4] == b"\x89PNG"
    view.close()
