"""The machinery every widget view shares: a view that redraws in place, and its wrapper.

A *view* (a subclass of :class:`FrameView`) owns one matplotlib figure, drawn once when
the view is made. ``view.update(**values)`` moves the figure's artists to show new values
(no new figure: that is what keeps a slider fast), and ``view.readout()`` returns, as
text, the numbers the frame shows. Views are plain Python objects, so tests build them
without a browser and look at their artists.

:func:`interactive_view` puts a view behind ipywidgets controls: each time a control
changes, it calls ``view.update`` with every control's value, then refreshes the picture
and the readout. The picture is

* under ``%matplotlib inline``: an ``ipywidgets.Image`` holding the figure as a PNG,
  re-rendered with Agg on each change (works everywhere, including under nbval);
* under ``%matplotlib widget`` (ipympl): the figure's own canvas, a widget that redraws
  itself and that you can turn with the mouse (3D views).

Either way a change redraws only what moves, on a kept background, and an Image is then
sent as JPEG (see :mod:`quatlesson.widgets.live`): the same picture, several times faster.

The box :func:`interactive_view` returns (a :class:`ViewBox`) is stored in the notebook
with its frame as a still picture beside the widget: a PNG, an ``<img>`` whose alt text is
the view's description, and the description and readout as plain text. A running
notebook shows the live widget; one not yet run (untrusted), a static deck or page, or
GitHub shows the picture instead of ``VBox(children=...)``.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Mapping

import ipywidgets as widgets
import matplotlib.pyplot as plt
from IPython.display import display
from matplotlib.figure import Figure

from quatlesson.described_figures import picture_bundle
from quatlesson.plotting import figure_description, figure_png
from quatlesson.widgets.live import LivePicture

#: The resolution (dots per inch) of the PNG pictures of inline views: the same as
#: matplotlib's inline figures, so a widget's picture and the still figure beside it match.
PICTURE_DPI = 100


class FrameView:
    """The base class of a widget view: a figure drawn once, redrawn in place.

    Subclasses set ``self.figure`` in ``__init__`` (or leave it None for a view that is
    only a readout) and implement :meth:`update` and :meth:`readout`.

    Examples
    --------
    >>> class Counter(FrameView):
    ...     def __init__(self, n):
    ...         self.update(n)
    ...     def update(self, n):
    ...         self.n = n
    ...     def readout(self):
    ...         return f"n = {self.n}"
    >>> view = Counter(1)
    >>> view.update(n=2)
    >>> print(view.readout())
    n = 2
    """

    figure: Figure | None = None

    def update(self, **values: object) -> None:
        """Show the frame for ``values`` (keyword arguments named like the controls)."""
        raise NotImplementedError

    def readout(self) -> str:
        """The numbers this frame shows, as text (printed under the picture)."""
        raise NotImplementedError

    def description(self) -> str:
        """What the picture shows, in words: its alt text, read out as it changes.

        By default the figure's own description (see
        :func:`~quatlesson.described_figures.figure_description`), made by the code that
        draws it; a view without a figure has none.
        """
        return "" if self.figure is None else figure_description(self.figure)

    def close(self) -> None:
        """Forget the figure (frees its memory; the view cannot be shown after this)."""
        if self.figure is not None:
            plt.close(self.figure)


def uses_widget_canvas(figure: Figure) -> bool:
    """True when ``figure`` has ipympl's canvas (``%matplotlib widget``), itself a widget."""
    return isinstance(figure.canvas, widgets.DOMWidget)


def picture_widget(figure: Figure) -> widgets.Widget:
    """The widget that shows ``figure``: ipympl's canvas, or an Image of its PNG."""
    if uses_widget_canvas(figure):
        figure.canvas.header_visible = False
        figure.canvas.resizable = False
        figure.canvas.live = LivePicture(figure, dpi=figure.dpi)
        return figure.canvas
    # At its own size in pixels: otherwise the browser stretches it to the page's width.
    width = round(figure.get_figwidth() * PICTURE_DPI)
    picture = widgets.Image(
        value=figure_png(figure, dpi=PICTURE_DPI),
        format="png",
        layout=widgets.Layout(width=f"{width}px", max_width="100%"),
    )
    # Later pictures keep what does not move (same pixels, drawn in a fraction of the time).
    picture.live = LivePicture(figure, dpi=PICTURE_DPI)
    return picture


def refresh_picture(picture: widgets.Widget, figure: Figure) -> None:
    """Show ``figure``'s current state in ``picture`` (made by :func:`picture_widget`).

    Examples
    --------
    >>> from quatlesson.widgets.plane import plane_frame
    >>> view = plane_frame(0)
    >>> picture = picture_widget(view.figure)
    >>> view.update(1.0)
    >>> refresh_picture(picture, view.figure)
    >>> picture.format, picture.live.kept_draws + picture.live.full_draws
    ('jpeg', 1)
    >>> view.close()
    """
    live = getattr(picture, "live", None)
    if live is not None and live.figure is not figure:
        live = None
    if uses_widget_canvas(figure):
        if live is None:
            figure.canvas.draw_idle()
        else:
            live.send_to_widget_canvas()
    elif live is None:
        picture.value = figure_png(figure, dpi=PICTURE_DPI)
    else:
        # While a slider moves, JPEG: made in a tenth of a PNG's time, and no change shows.
        with picture.hold_sync():
            picture.format = "jpeg"
            picture.value = live.jpeg()


def readout_html(text: str, description: str = "", colour: str | None = None) -> str:
    """A readout's text as HTML: monospaced, line breaks kept, after the picture's words.

    The whole is a polite live region, so a screen reader reads the new description and
    numbers each time a control changes them.

    Examples
    --------
    >>> text = readout_html("n = 2", "A dot at 2.")
    >>> text.startswith('<div role="status" aria-live="polite">'), "A dot at 2." in text
    (True, True)
    """
    style = "margin: 0" if colour is None else f"margin: 0; color: {colour}"
    words = (
        f"<p style='margin: 0 0 4px 0; font-style: italic'>{html.escape(description)}</p>"
        if description
        else ""
    )
    return (
        f'<div role="status" aria-live="polite">{words}'
        f"<pre style='{style}'>{html.escape(text)}</pre></div>"
    )


def view_in_words(view: FrameView) -> str:
    """What the view's frame shows, in words: its description, then its readout.

    Examples
    --------
    >>> from quatlesson.widgets.plane import plane_frame
    >>> view = plane_frame(90)
    >>> view_in_words(view).splitlines() == [view.description(), *view.readout().splitlines()]
    True
    >>> view.close()
    """
    return "\n".join(part for part in (view.description(), view.readout()) if part)


def frame_bundle(view: FrameView) -> dict[str, str]:
    """The view's frame, as it is now, as a still output: PNG, ``<img>`` with alt, words.

    The PNG is drawn with Agg under any backend (ipympl too), at :data:`PICTURE_DPI`. A
    view without a figure gets only its words, as ``text/plain``.

    Examples
    --------
    >>> from quatlesson.widgets.plane import plane_frame
    >>> view = plane_frame(90)
    >>> bundle = frame_bundle(view)
    >>> sorted(bundle)
    ['image/png', 'text/html', 'text/plain']
    >>> bundle["text/plain"] == view_in_words(view)
    True
    >>> view.close()
    """
    words = view_in_words(view)
    if view.figure is None:
        return {"text/plain": words}
    png = figure_png(view.figure, dpi=PICTURE_DPI)
    return picture_bundle(png, view.description(), words)


class ViewBox(widgets.VBox):
    """The box of a widget view (made by :func:`interactive_view`): a VBox whose output
    also carries the view's frame as a still picture (:func:`frame_bundle`).

    Its children and ``box.view`` are those of a plain VBox. Where the widget can be
    drawn (a running notebook) JupyterLab shows the widget, which it prefers; elsewhere
    (an untrusted notebook, a static page, GitHub) the picture and its alt text.

    Examples
    --------
    >>> from quatlesson.widgets.plane import plane_widget
    >>> box = plane_widget(90)
    >>> bundle = box._repr_mimebundle_()
    >>> sorted(bundle)
    ['application/vnd.jupyter.widget-view+json', 'image/png', 'text/html', 'text/plain']
    >>> bundle["text/plain"] == view_in_words(box.view)
    True
    >>> box.view.close()
    """

    view: FrameView | None = None

    def _repr_mimebundle_(self, **kwargs: object) -> dict:
        bundle = super()._repr_mimebundle_(**kwargs)
        if self.view is None:  # a box made by hand, without a view: a plain VBox
            return bundle
        return {**bundle, **frame_bundle(self.view)}


def interactive_view(
    view: FrameView,
    controls: Mapping[str, widgets.ValueWidget],
    convert: Callable[..., dict] | None = None,
    layout: widgets.Widget | None = None,
) -> widgets.VBox:
    """The view behind its controls: controls, then the picture, then the readout.

    Parameters
    ----------
    view : FrameView
        The view, already drawn for the controls' starting values.
    controls : dict of name -> widget
        Each widget's ``value`` is passed to ``view.update`` under its name.
    convert : function, optional
        Turns the controls' values (as keyword arguments) into ``view.update``'s keyword
        arguments, e.g. eight sliders into two quaternions.
    layout : widget, optional
        A box holding the controls arranged as you like (e.g. rows of an HBox); by
        default they are stacked one under another.

    Returns
    -------
    ViewBox
        A VBox: display it (as a cell's last expression). ``box.view`` is the view. Its
        output carries the frame shown when it is displayed as a still picture too.

    Notes
    -----
    A ValueError or TypeError raised while updating (a value the view refuses, e.g. a
    zero axis) is shown in red in the readout instead of vanishing into the browser's
    console; the previous picture stays.

    Examples
    --------
    >>> from quatlesson.widgets.plane import PlaneRotationView
    >>> slider = angle_slider("angle", 30)
    >>> box = interactive_view(PlaneRotationView(30, degrees=True), {"angle": slider})
    >>> slider.value = 90
    >>> box.view.angle_degrees
    90.0
    >>> box.view.close()
    """
    readout = widgets.HTML(value=readout_html(view.readout(), view.description()))
    children = [layout if layout is not None else widgets.VBox(list(controls.values()))]
    picture = None
    if view.figure is not None:
        picture = picture_widget(view.figure)
        children.append(picture)
    children.append(readout)

    def refresh(change: object = None) -> None:
        values = {name: control.value for name, control in controls.items()}
        try:
            view.update(**(convert(**values) if convert else values))
        except (ValueError, TypeError) as error:
            readout.value = readout_html(str(error), colour="#cf222e")
            return
        if picture is not None:
            refresh_picture(picture, view.figure)
        readout.value = readout_html(view.readout(), view.description())

    for control in controls.values():
        control.observe(refresh, names="value")
    box = ViewBox(children)
    box.view = view
    return box


def show_figure(figure: Figure) -> None:
    """Display ``figure`` in the notebook, whichever backend is on (inline or widget).

    Use it in the plain cell beside a widget, to show the frame its numbers describe.
    Under ``%matplotlib inline`` this is the figure as a PNG (nbval compares only its
    ``<Figure size ...>`` text). Under ``%matplotlib widget`` it is ipympl's canvas, whose
    stored output carries a base64 PNG in ``text/html``: tag that cell
    ``nbval-ignore-output``, or print the readout in one cell and show the figure in another.

    Examples
    --------
    >>> from quatlesson.widgets.plane import plane_frame
    >>> view = plane_frame(0)
    >>> show_figure(view.figure)  # outside a notebook, only the figure's name is printed
    Figure(450x450)
    >>> view.close()
    """
    display(figure.canvas if uses_widget_canvas(figure) else figure)


def angle_slider(
    description: str = "angle (°)",
    value: float = 0.0,
    minimum: float = -180.0,
    maximum: float = 180.0,
    step: float = 5.0,
) -> widgets.FloatSlider:
    """A slider for an angle in degrees, the same look in every notebook.

    Examples
    --------
    >>> angle_slider("θ (°)", 90).value
    90.0
    """
    slider = number_slider(description, value, minimum, maximum, step, readout_format=".0f")
    slider.tooltip = f"{description}: an angle in degrees, from {minimum:g} to {maximum:g}"
    return slider


def number_slider(
    description: str,
    value: float = 0.0,
    minimum: float = -1.0,
    maximum: float = 1.0,
    step: float = 0.05,
    readout_format: str = ".2f",
) -> widgets.FloatSlider:
    """A slider for a real number (an axis component, a step t), the same look everywhere.

    Examples
    --------
    >>> number_slider("a_x", 1.0).value
    1.0
    """
    return widgets.FloatSlider(
        value=value,
        min=minimum,
        max=maximum,
        step=step,
        description=description,
        continuous_update=True,
        readout_format=readout_format,
        tooltip=f"{description}: from {minimum:g} to {maximum:g}, in steps of {step:g}",
        style={"description_width": "initial"},
        layout=widgets.Layout(width="420px"),
    )


def integer_slider(
    description: str, value: int = 0, minimum: int = -3, maximum: int = 3
) -> widgets.IntSlider:
    """A slider for a whole number (a coefficient kept exact).

    Examples
    --------
    >>> integer_slider("w", 2).value
    2
    """
    return widgets.IntSlider(
        value=value,
        min=minimum,
        max=maximum,
        step=1,
        description=description,
        continuous_update=True,
        tooltip=f"{description}: a whole number from {minimum} to {maximum}",
        style={"description_width": "initial"},
        layout=widgets.Layout(width="220px"),
    )
