"""The conventions box of notebook 00: its scipy conversions, run as the text writes them."""

import re
from pathlib import Path

import nbformat
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from quatlesson import Quaternion

NOTEBOOK = Path(__file__).parent.parent / "notebooks" / "00_start_here.ipynb"


def conventions_box() -> str:
    cells = nbformat.read(NOTEBOOK, as_version=4).cells
    boxes = [c.source for c in cells if c.source.startswith("### Other books, other conventions")]
    assert len(boxes) == 1, "notebook 00 has one conventions box"
    return boxes[0]


def code_spans(text: str) -> list[str]:
    return re.findall(r"`([^`]+)`", text)


@pytest.mark.parametrize("seed", range(20))
def test_the_scipy_conversions_the_box_writes_are_right(seed):
    spans = code_spans(conventions_box())
    to_scipy = next(span for span in spans if span.startswith("Rotation.from_quat("))
    from_scipy = next(span for span in spans if span.endswith("rotation.as_quat()"))
    back = next(span for span in spans if span.startswith("Quaternion(w, x, y, z)"))
    q = Quaternion(*np.random.default_rng(seed).normal(size=4)).normalized()
    rotation = eval(to_scipy, {"Rotation": Rotation, "q": q})
    assert np.allclose(rotation.as_matrix(), q.to_matrix())
    names = {"rotation": rotation, "Quaternion": Quaternion}
    exec(from_scipy, names)
    assert np.allclose(eval(back, names).to_matrix(), q.to_matrix())


def test_the_box_names_jpl_as_ij_equals_minus_k_and_passive_as_the_inverse():
    box = conventions_box()
    assert "JPL" in box and "$ij = -k$" in box and "$q^*$" in box
    assert "some graphics books" not in box
    # The box's claim: JPL's product is Hamilton's with the factors swapped, so ij = -k there.
    i, j, k = Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1)
    assert j * i == -k
    # A passive rotation by q turns the frame; the point's coordinates change by q*.
    q = Quaternion.from_axis_angle((0, 0, 1), 30, degrees=True)
    frame_x = q.rotate((1, 0, 0))
    assert np.allclose(q.conjugate().rotate(frame_x), (1, 0, 0))
