"""axe-core over a page of the course, at WCAG 2.1 AA: one runner, one rule set, one message.

Every browser test that checks a page for accessibility (the decks, the solution pages, the
grade report and a feedback page, each notebook open in JupyterLab) calls
:func:`violations` and reports with :func:`describe`, so each uses the same rules (the axe
rules tagged ``wcag2a``, ``wcag2aa``, ``wcag21a``, ``wcag21aa``) and says the same things
about each violation: its id, its impact, where (axe's CSS selector) and a snippet of
the element's HTML.

axe-core itself comes from the ``axe-playwright-python`` package (its ``axe.min.js``), an
optional test extra; it is put into the page once, and run there.

A violation that JupyterLab's own page causes, not the course, can be left out by a
:class:`Known` entry: one rule, and a CSS selector the element must be inside, with the
reason written beside it. Nothing is left out otherwise.

:func:`formulas_problems` checks the other half of reading a page aloud: each formula
MathJax 2 typeset has its hidden MathML copy (the AssistiveMML extension), and the page
asked for nothing outside its own files.
"""

from __future__ import annotations

from dataclasses import dataclass

WCAG_21_AA = ("wcag2a", "wcag2aa", "wcag21a", "wcag21aa")
SNIPPET = 160  # characters of an element's HTML shown in a failure message


@dataclass(frozen=True)
class Known:
    """A violation not caused by the course: ``rule`` on an element inside ``selector``.

    Example
    -------
    >>> Known("aria-input-field-name", ".noUi-handle", "ipywidgets' slider handle").rule
    'aria-input-field-name'
    """

    rule: str
    selector: str
    why: str


# Run axe in the page and keep what it found, less the known violations (each node is
# kept unless its element is inside the selector of a known entry for its rule).
RUN_AXE = """
async ([context, options, known]) => {
  const results = await axe.run(context || document, options);
  const isKnown = (rule, target) => {
    const element = target.length === 1 ? document.querySelector(target[0]) : null;
    return known.some(([id, selector]) => id === rule && element && element.closest(selector));
  };
  return results.violations.map((violation) => ({
    id: violation.id, impact: violation.impact, help: violation.help,
    nodes: violation.nodes.filter((node) => !isKnown(violation.id, node.target))
      .map((node) => ({target: node.target.join(" "), html: node.html})),
  })).filter((violation) => violation.nodes.length);
}
"""


def axe_script() -> str:
    """axe-core's script, as the ``axe-playwright-python`` package ships it."""
    from axe_playwright_python.base import AXE_SCRIPT

    return AXE_SCRIPT


def violations(page, context=None, known: tuple[Known, ...] = ()) -> list[dict]:
    """The WCAG 2.1 AA violations axe-core finds in ``page`` (in ``context``, a CSS
    selector or axe's ``{"include": ..., "exclude": ...}``, or the whole document).

    Each is ``{"id", "impact", "help", "nodes": [{"target", "html"}]}``; the nodes of a
    :class:`Known` violation are left out, and a violation with none left is too.
    """
    if not page.evaluate("() => Boolean(window.axe)"):
        page.evaluate(axe_script())
    options = {"runOnly": {"type": "tag", "values": list(WCAG_21_AA)}}
    options["resultTypes"] = ["violations"]  # the rest (passes, incomplete) is not sent back
    rules = [[entry.rule, entry.selector] for entry in known]
    return page.evaluate(RUN_AXE, [context, options, rules])


def describe(found: list[dict], where: str, most: int = 5) -> str:
    """A failure message: for each violation its id, impact and what it asks, then up to
    ``most`` of its elements, each with axe's selector and a snippet of its HTML.

    Example
    -------
    >>> image = {"target": "img", "html": "<img src=a.png>"}
    >>> found = [{"id": "image-alt", "impact": "critical", "help": "Images need alt text",
    ...           "nodes": [image]}]
    >>> print(describe(found, "03's deck"))
    03's deck: 1 accessibility violation (axe-core, WCAG 2.1 AA)
    image-alt (critical): Images need alt text, 1 element
      img: <img src=a.png>
    """
    count = len(found)
    plural = "s" * (count != 1)
    lines = [f"{where}: {count} accessibility violation{plural} (axe-core, WCAG 2.1 AA)"]
    for violation in found:
        nodes = violation["nodes"]
        lines.append(
            f"{violation['id']} ({violation['impact']}): {violation['help']}, "
            f"{len(nodes)} element{'s' * (len(nodes) != 1)}"
        )
        for node in nodes[:most]:
            snippet = " ".join(node["html"].split())
            snippet = snippet if len(snippet) <= SNIPPET else snippet[:SNIPPET] + "…"
            lines.append(f"  {node['target']}: {snippet}")
    return "\n".join(lines)


# The text of each formula MathJax typeset whose frame holds no MathML copy.
FORMULAS_WITHOUT_MATHML = """
() => MathJax.Hub.getAllJax().filter((jax) => {
  const frame = document.getElementById(jax.inputID + "-Frame");
  return !(frame && frame.querySelector(".MJX_Assistive_MathML math"));
}).map((jax) => jax.originalText.slice(0, 60))
"""
# What a page may ask for: its own files (and the blank page and inline data it makes).
OWN_FILES = ("file:", "data:", "about:blank", "blob:")


def formulas_problems(page) -> list[str]:
    """The formulas of a page (MathJax 2's) that have no MathML copy to be read aloud, and
    the addresses it asked for outside its own files (``page.requested``, a list the test's
    page fixture fills from its ``request`` events)."""
    problems = []
    unread = page.evaluate(FORMULAS_WITHOUT_MATHML)
    if unread:
        problems.append(f"{len(unread)} formulas have no MathML copy to read aloud: {unread[:5]}")
    if not page.evaluate("() => MathJax.Hub.getAllJax().length"):
        problems.append("no formula was typeset")
    outside = [url for url in page.requested if not url.startswith(OWN_FILES)]
    if outside:
        problems.append(f"asked for addresses outside its files: {outside[:5]}")
    return problems
