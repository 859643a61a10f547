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
    assert "JPL" in box and "$ij = -k$" in box and "$q^*\\,p\\,q$" in box
    assert "some graphics books" not in box
    # The box as corrected: a JPL quaternion has the same four numbers, never conjugated.
    flat = " ".join(box.split())
    assert "same four numbers" in flat and "*do not conjugate* a JPL quaternion" in flat
    assert "The two flips cancel" in flat
    # Its claim: JPL's product is Hamilton's with the factors swapped, so ij = -k there.
    i, j, k = Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1)

    def jpl(a: Quaternion, b: Quaternion) -> Quaternion:
        return b * a

    assert jpl(i, j) == -k
    # The two flips cancel: JPL's q takes world coordinates to the body's with its own
    # product, q ⊗ v ⊗ q*; ours takes the body's to the world's, q v q*. Same four numbers.
    q = Quaternion(*np.random.default_rng(0).normal(size=4)).normalized()
    body = (0.3, -1.2, 2.0)
    world = q.rotate(body)
    v_world = Quaternion(0, *world)
    back = jpl(jpl(q, v_world), q.conjugate())
    assert np.allclose((back.x, back.y, back.z), body)
    # And its kinematics: q̇ = ½ q ω here is ½ ω ⊗ q there, the same product.
    omega = Quaternion(0, 0.1, -0.4, 0.7)
    there, here = jpl(omega, q), q * omega
    assert np.allclose((there.w, there.x, there.y, there.z), (here.w, here.x, here.y, here.z))
    # A passive rotation by q turns the frame; the point's coordinates change by q* p q.
    q = Quaternion.from_axis_angle((0, 0, 1), 30, degrees=True)
    frame_x = q.rotate((1, 0, 0))
    p = Quaternion(0, *frame_x)
    in_turned_axes = q.conjugate() * p * q
    assert np.allclose((in_turned_axes.x, in_turned_axes.y, in_turned_axes.z), (1, 0, 0))
