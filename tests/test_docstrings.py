"""Every Example in every docstring of the quatlesson package runs and prints what it says.

Modules are found with ``pkgutil.walk_packages``, so a module added later is covered
without editing this file. A module without examples passes; a failing example fails.
"""

import doctest
import importlib
import io
import pkgutil
import sys

import pytest

import quatlesson

OPTIONS = doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS


def package_modules() -> list[str]:
    """The names of quatlesson and all its modules and subpackages, sorted.

    ``__main__`` modules are left out: importing one runs its command.
    """
    names = {quatlesson.__name__}
    for module in pkgutil.walk_packages(quatlesson.__path__, prefix="quatlesson."):
        if not module.name.endswith(".__main__"):
            names.add(module.name)
    return sorted(names)


def docstring_examples(module_name: str) -> list[doctest.DocTest]:
    """The docstrings with examples among the objects defined in that module."""
    module = importlib.import_module(module_name)
    tests = doctest.DocTestFinder().find(module, module_name)
    return [test for test in tests if test.examples]


def close_figures() -> None:
    """Doctests of plotting modules may leave figures open: close them between modules."""
    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")


MODULES = package_modules()


def test_the_package_modules_are_found():
    assert "quatlesson" in MODULES
    assert "quatlesson.quaternion" in MODULES
    assert "quatlesson.exercises" in MODULES


def test_the_core_has_examples_to_run():
    examples = sum(len(test.examples) for test in docstring_examples("quatlesson.quaternion"))
    assert examples >= 20


@pytest.mark.parametrize("module_name", MODULES)
def test_docstring_examples(module_name):
    runner = doctest.DocTestRunner(optionflags=OPTIONS)
    report = io.StringIO()
    try:
        for test in docstring_examples(module_name):
            runner.run(test, out=report.write)
    finally:
        close_figures()
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} failing example(s) in {module_name}:\n" + (
        report.getvalue()
    )
