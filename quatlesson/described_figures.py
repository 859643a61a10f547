"""Text descriptions of the course's figures, shown as the pictures' alt text.

A figure of the course carries a short description, made by the code that draws it from
the same numbers (``"The F turned 90° about (0.00, 0.00, 1.00): its top points along
+z, its front faces +x."``). Each axes holds its own (:func:`set_description`);
:func:`figure_description` joins them, panel by panel, and makes one from the titles,
axis labels and legend of an axes that has none.

In a notebook, importing :mod:`quatlesson.plotting` calls :func:`show_with_alt_text`:
from then on a figure is displayed with, besides its PNG, an HTML ``<img>`` whose ``alt``
is its description (what JupyterLab and the exported slides show; a screen reader reads
it), and, for a figure the course described, the description as its plain text (what
nbval compares, so the description is tested against the numbers). A widget view is
stored the same way, beside the widget (:func:`picture_bundle`, used by
:class:`quatlesson.widgets.ViewBox`), so its frame shows where no kernel runs it.
"""

from __future__ import annotations

import base64
import html

from matplotlib.axes import Axes
from matplotlib.figure import Figure

#: The attribute under which an axes keeps its description.
_ATTRIBUTE = "quatlesson_description"


def set_description(ax: Axes, text: str) -> None:
    """Give ``ax`` the description ``text`` (say what it shows, with its numbers).

    Examples
    --------
    >>> from quatlesson.plotting import plane_axes
    >>> ax = plane_axes()
    >>> set_description(ax, "The point 1 + 2i.")
    >>> figure_description(ax.figure)
    'The point 1 + 2i.'
    >>> import matplotlib.pyplot as plt; plt.close(ax.figure)
    """
    setattr(ax, _ATTRIBUTE, text)


def is_described(figure: Figure) -> bool:
    """True when some axes of ``figure`` has a description of its own."""
    return any(getattr(ax, _ATTRIBUTE, None) for ax in figure.axes)


def axes_description(ax: Axes) -> str:
    """The description of ``ax``: its own, or one read off its title, labels and legend.

    Examples
    --------
    >>> from quatlesson.plotting import new_figure
    >>> ax = new_figure().add_subplot()
    >>> _ = ax.plot([0, 1], [0, 1], label="speed")
    >>> _ = ax.set(title="Speed", xlabel="t (s)", ylabel="°/s"); _ = ax.legend()
    >>> axes_description(ax)
    'Speed: a plot of °/s against t (s); lines: speed.'
    >>> import matplotlib.pyplot as plt; plt.close(ax.figure)
    """
    own = getattr(ax, _ATTRIBUTE, None)
    if own:
        return own
    title = ax.get_title() or "A plot"
    text = title
    labels = [ax.get_ylabel(), ax.get_xlabel()]
    if all(labels) and ax.name == "rectilinear":
        text += f": a plot of {labels[0]} against {labels[1]}"
    legend = ax.get_legend()
    if legend is not None:
        text += "; lines: " + ", ".join(entry.get_text() for entry in legend.get_texts())
    return text + "."


def figure_description(figure: Figure) -> str:
    """The description of the whole figure: its panels' descriptions, left to right.

    Examples
    --------
    >>> from quatlesson.plotting import new_figure
    >>> figure = new_figure()
    >>> for name in ("left", "right"):
    ...     set_description(figure.add_subplot(1, 2, 1 if name == "left" else 2), name + ".")
    >>> figure_description(figure)
    'Two panels. Left: left. Right: right.'
    >>> import matplotlib.pyplot as plt; plt.close(figure)
    """
    axes = [ax for ax in figure.axes if ax.get_visible()]
    if len(axes) == 1:
        return axes_description(axes[0])
    if len(axes) == 2:
        left, right = (axes_description(ax) for ax in axes)
        return f"Two panels. Left: {left} Right: {right}"
    return " ".join(
        f"Panel {number}: {axes_description(ax)}" for number, ax in enumerate(axes, start=1)
    )


def img_html(png: bytes, alt: str) -> str:
    """An HTML ``<img>`` of ``png`` (embedded) with ``alt`` as its alt text.

    Examples
    --------
    >>> img_html(b"\\x89PNG", 'The "F".')
    '<img src="data:image/png;base64,iVBORw==" alt="The &quot;F&quot;.">'
    """
    data = base64.b64encode(png).decode("ascii")
    return f'<img src="data:image/png;base64,{data}" alt="{html.escape(alt)}">'


def picture_bundle(png: bytes, alt: str, text: str) -> dict[str, str]:
    """A picture as a notebook output shows it: its PNG, an ``<img>`` with alt text, words.

    The keys are mime types, as in a stored output's ``data``: ``image/png`` (base64),
    ``text/html`` (:func:`img_html`, what JupyterLab shows in an untrusted notebook and a
    static page shows) and ``text/plain`` (``text``: what the picture shows, in words).

    Examples
    --------
    >>> bundle = picture_bundle(b"\\x89PNG", "The F.", "The F.\\nq = 1")
    >>> sorted(bundle), bundle["image/png"], bundle["text/plain"]
    (['image/png', 'text/html', 'text/plain'], 'iVBORw==', 'The F.\\nq = 1')
    """
    return {
        "image/png": base64.b64encode(png).decode("ascii"),
        "text/html": img_html(png, alt),
        "text/plain": text,
    }


def _png_of(figure: Figure, formatter: object) -> bytes | None:
    """The PNG the notebook's own formatter makes of ``figure`` (None if it makes none)."""
    png = formatter(figure)
    if isinstance(png, tuple):  # (data, metadata)
        png = png[0]
    if isinstance(png, str):
        png = base64.b64decode(png)
    return png


def show_with_alt_text() -> None:
    """In IPython, display every figure with its description as alt text (see above).

    Outside IPython, or without matplotlib's inline PNG formatter, it does nothing.
    """
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with Jupyter
        return
    shell = get_ipython()
    if shell is None:
        return
    formatters = shell.display_formatter.formatters
    png_formatter = formatters["image/png"]

    def figure_html(figure: Figure) -> str | None:
        try:
            png_formatter.lookup(figure)
        except KeyError:  # figures are not shown as PNG here (e.g. svg chosen)
            return None
        png = _png_of(figure, png_formatter)
        return None if png is None else img_html(png, figure_description(figure))

    def figure_text(figure: Figure, printer: object, cycle: bool) -> None:
        printer.text(figure_description(figure) if is_described(figure) else repr(figure))

    formatters["text/html"].for_type(Figure, figure_html)
    formatters["text/plain"].for_type(Figure, figure_text)
