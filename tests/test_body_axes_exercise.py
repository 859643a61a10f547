"""04's exercise on body axes: yaw 90° about the world's z, then pitch 60° about the drone's
own y. The answer is checked against scipy's intrinsic Euler angles (upper-case axes turn
about the body's own axes), and the classic slip, the other order, is named; in every
student's variant (other angles) too."""

from __future__ import annotations

import json
from pathlib import Path

from scipy.spatial.transform import Rotation

from quatlesson import Quaternion
from quatlesson.exercises import check, hint, solution

NOTEBOOK = Path(__file__).resolve().parent.parent / "notebooks" / "04_composing_rotations.ipynb"
YAW = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
PITCH = Quaternion.from_axis_angle((0, 1, 0), 60, degrees=True)


def scipy_answer() -> Quaternion:
    x, y, z, w = Rotation.from_euler("ZY", [90, 60], degrees=True).as_quat()
    return Quaternion(w, x, y, z)


def test_the_body_axes_answer_is_scipys_intrinsic_rotation():
    right = scipy_answer()
    assert check("body-axes", right).correct
    assert check("body-axes", -right).correct
    assert check("body-axes", tuple(round(part, 3) for part in right)).correct


def test_the_other_order_is_named_as_the_worlds_axis():
    feedback = check("body-axes", PITCH * YAW)
    assert not feedback.correct
    assert "q2 q1" in feedback.message and "world's y" in feedback.message


def test_no_hint_passes_and_the_solution_is_the_notebooks():
    for step in range(3):
        assert not check("body-axes", str(hint("body-axes"))).correct, step
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    (cell,) = [c for c in cells if 'check("body-axes"' in "".join(c["source"])]
    assert "### BEGIN SOLUTION" in "".join(cell["source"])
    assert "body-axes" in str(solution("body-axes"))


def test_every_variant_names_the_other_order_and_agrees_with_scipy():
    from quatlesson.exercises.variants import variant_of
    from quatlesson.exercises.variants.judging import check_variant

    for number in range(50):
        variant = variant_of("body-axes", f"student {number}")
        yaw, pitch = variant.numbers["yaw"], variant.numbers["pitch"]
        x, y, z, w = Rotation.from_euler("ZY", [yaw, pitch], degrees=True).as_quat()
        assert check_variant("body-axes", (w, x, y, z), variant).correct, variant
        q1 = Quaternion.from_axis_angle((0, 0, 1), yaw, degrees=True)
        q2 = Quaternion.from_axis_angle((0, 1, 0), pitch, degrees=True)
        other_order = check_variant("body-axes", q2 * q1, variant)
        assert other_order.mistake == "q2 q1, the world's y", variant
