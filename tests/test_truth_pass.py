"""The second truth pass (issue 23) on notebooks 00, 06, 07, 08 and their modules.

One test (or a few) per class of fault: a claim of exactness the numbers do not bear out,
a convention stated wrongly, an advantage oversold, and pacing (what a first course can
skip is marked "Going further" in the text, in the slide metadata and in 00's map). Each
reads the package's numbers or the notebooks' sources, so it fails on the code before the
pass. The imports are inside the tests, so that a function missing from the old package
fails its own tests only.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import nbformat
import numpy as np
import pytest

from quatlesson import Quaternion

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
MINE = {
    "00": "00_start_here.ipynb",
    "06": "06_animating_rotations.ipynb",
    "07": "07_the_alternatives.ipynb",
    "08": "08_quaternions_in_practice.ipynb",
}
GOING_FURTHER_TAG = "going-further"


def cells(name: str) -> list:
    return nbformat.read(NOTEBOOKS / MINE[name], as_version=4).cells


def prose(name: str) -> str:
    """Everything a learner reads in a notebook: markdown, code and printed output."""
    parts = []
    for cell in cells(name):
        parts.append(cell.source)
        for output in cell.get("outputs", []):
            parts.append(output.get("text", "") or output.get("data", {}).get("text/plain", ""))
    return "\n".join(parts)


def outputs(name: str) -> str:
    """What the code cells of a notebook printed."""
    parts = []
    for cell in cells(name):
        for output in cell.get("outputs", []):
            parts.append(output.get("text", "") or output.get("data", {}).get("text/plain", ""))
    return "\n".join(parts)


def markdown(name: str) -> str:
    """The prose of a notebook, its line breaks and runs of spaces made single spaces."""
    text = " ".join(cell.source for cell in cells(name) if cell.cell_type == "markdown")
    return " ".join(text.split())


def the_rates(t: float) -> tuple[float, float, float]:
    """Notebook 08's gyroscope: mostly about z, with a wobble."""
    return 0.5 * math.sin(t), 0.3 * math.cos(2 * t), 2.0


def degrees_apart(p: Quaternion, q: Quaternion) -> float:
    return math.degrees((p.conjugate() * q).to_axis_angle()[1])


# ----- claims of exactness -----------------------------------------------------------------


def test_the_closed_form_of_slerp_needs_no_nlerp_fallback():
    """Near parallel keys the old closed form switched to nlerp, up to 5e-7 off slerp."""
    from quatlesson.interpolation import NEARLY_PARALLEL, nlerp, slerp_closed_form

    q0 = Quaternion(1.0)
    worst_closed, worst_nlerp = 0.0, 0.0
    for degrees in (1e-12, 1e-6, 1e-3, 0.5, 1.0, 1.8):
        omega = math.radians(degrees)
        q1 = Quaternion(math.cos(omega), 0.0, 0.0, math.sin(omega))
        for t in np.linspace(0, 1, 41):
            truth = np.array([math.cos(t * omega), 0, 0, math.sin(t * omega)])
            closed = slerp_closed_form(q0, q1, t).to_array()
            worst_closed = max(worst_closed, np.abs(closed - truth).max())
            if q1.w > NEARLY_PARALLEL:
                worst_nlerp = max(worst_nlerp, np.abs(nlerp(q0, q1, t).to_array() - truth).max())
    assert worst_closed < 1e-15
    assert 4e-7 < worst_nlerp < 6e-7  # what the fallback cost: not "far below round-off"


def test_the_slerp_docstrings_no_longer_promise_what_nlerp_does_not_give():
    import quatlesson.interpolation as interpolation

    text = " ".join(
        [
            interpolation.__doc__,
            interpolation.slerp_closed_form.__doc__,
            Path(interpolation.__file__).read_text(encoding="utf-8"),
        ]
    )
    assert "under 1e-7" not in text and "below 1e-7" not in text
    assert "far below round-off" not in markdown("06")
    assert "5e-7" in text


def test_the_exponential_step_is_not_the_truth_and_the_midpoint_is_close_to_it():
    from quatlesson.practice import fine_integration, integrate_rate

    start = Quaternion(1.0)
    truth = fine_integration(start, the_rates, 10.0, 1000)
    off = {
        method: degrees_apart(truth, integrate_rate(start, the_rates, 10.0, 1000, method)[-1])
        for method in ("euler", "exponential", "midpoint", "rk4")
    }
    assert 0.6 < off["exponential"] < 0.8 and 0.6 < off["euler"] < 0.8
    assert off["midpoint"] < 0.002
    assert off["rk4"] < 1e-5
    for method in ("exponential", "midpoint"):  # a constant ω: one turn a step, exact
        spun = integrate_rate(start, lambda t: (0, 0, 2.0), 0.5, 7, method)[-1]
        assert degrees_apart(spun, Quaternion.from_axis_angle((0, 0, 1), 1.0)) < 1e-9


def test_08_compares_with_the_truth_not_with_an_exact_step():
    text = markdown("08")
    assert not re.search(r"exact steps|vs exact|the exact step", prose("08"), re.IGNORECASE)
    assert "fine_integration" in prose("08") and "midpoint" in text
    assert "coning" in text.lower()


def test_the_exact_step_docstring_says_when_it_is_exact():
    from quatlesson.practice import exact_step

    assert "only while" in exact_step.__doc__ and "constant" in exact_step.__doc__


# ----- conventions -------------------------------------------------------------------------


def test_00_never_tells_a_student_to_conjugate_a_jpl_quaternion():
    text = markdown("00")
    assert "its quaternion is the inverse" not in text
    assert "JPL texts are usually passive" not in text
    assert "do not conjugate" in text.lower() and "same four numbers" in text
    assert "the nose in the world (q p q*): j   back in the body (JPL): i" in prose("00")


def test_08_says_a_jpl_quaternion_has_the_same_numbers_and_the_kinematics_swap():
    text = markdown("08")
    assert "JPL" in text and "same four numbers" in text
    assert r"\tfrac12\,\omega \otimes q" in text
    printed = outputs("08")
    ours = re.search(r"this course's q ω: (.+)", printed)[1]
    theirs = re.search(r"JPL's   ω ⊗ q:\s+(.+)", printed)[1]
    assert ours.strip() == theirs.strip()


def test_the_rotation_vector_is_twice_the_log_only_for_w_at_least_0():
    from quatlesson.practice import log

    q = Quaternion.from_axis_angle((0, 0, 1), 300, degrees=True)  # w < 0
    assert math.degrees(2 * log(q).norm()) == pytest.approx(300)
    assert math.degrees(2 * log(-q).norm()) == pytest.approx(60)
    assert "only when ``w >= 0``" in log.__doc__
    assert re.search(r"rotation vector.{0,120}only for\s+\$w \\ge 0\$", markdown("08"), re.DOTALL)


def test_07_gives_a_robots_enu_angles_as_well_as_an_aircrafts_ned_ones():
    text = markdown("07")
    assert "ENU" in text and "NED" in text and "ROS" in text
    assert "in ROS's axes: yaw, pitch, roll = [60.0, -20.0, 10.0]" in prose("07")


def test_08_says_a_first_person_camera_yaws_about_the_worlds_up():
    text = markdown("08")
    assert "A joystick's yaw" not in text
    assert "first-person camera" in text and "roll" in text
    tilts = dict(
        re.findall(
            r"(yaw local|yaw about the world's up), pitch local: the horizon "
            r"tilts ([\d.]+)°",
            prose("08"),
        )
    )
    assert float(tilts["yaw local"]) > 10 and float(tilts["yaw about the world's up"]) == 0


# ----- overselling -------------------------------------------------------------------------


SQUAD_KEYS = [
    Quaternion.from_axis_angle(axis, angle, degrees=True)
    for axis, angle in (((0, 0, 1), 0), ((0, 0, 1), 90), ((1, 0, 0), 60), ((0, 1, 1), 150))
]


def test_squad_is_not_at_constant_speed_until_its_time_is_reparametrised():
    from quatlesson.animation import angle_between, successive_angles
    from quatlesson.interpolation import even_speed_frames, squad_frames

    speeds = successive_angles(squad_frames(SQUAD_KEYS, 30), degrees=True)
    assert speeds.min() == pytest.approx(1.1, abs=0.05)
    assert speeds.max() == pytest.approx(6.4, abs=0.05)
    even = even_speed_frames(SQUAD_KEYS, 30)
    even_speeds = successive_angles(even, degrees=True)
    assert len(even) == 91 and even_speeds.max() - even_speeds.min() < 1e-6
    for key in SQUAD_KEYS:  # the same curve: it still passes every key
        assert min(angle_between(frame, key, degrees=True) for frame in even) < 2.1
    text = markdown("06")
    assert "C^1" in text and "not** at constant speed" in text and "Reparametrising time" in text


def test_nlerp_costs_12_multiplications_and_shaders_blend_linearly():
    from quatlesson.interpolation import nlerp_operations

    assert nlerp_operations() == {"multiplications": 12, "square roots": 1, "divisions": 4}
    text = markdown("06")
    assert "8 multiplications" not in text
    assert "shader that blends with the plain formula" not in text
    assert "linearly" in text


def test_07_composes_axis_angle_by_rodrigues_formula():
    text, printed = markdown("07"), outputs("07")
    assert "Rodrigues' composition formula" in text
    compose = next(line for line in printed.splitlines() if line.startswith("compose "))
    assert compose.count("no direct rule") == 1 and "Rodrigues" in compose
    rodrigues = re.search(r"Rodrigues: (.+)", printed)[1]
    product = re.search(r"q2 q1:\s+(.+)", printed)[1]
    assert rodrigues.strip() == product.strip()


def test_slerp_is_never_oversold_as_nlerp_free_of_cost():
    assert "far below round-off" not in prose("06")
    assert "nlerp is up to 5e-07 off slerp" in prose("06")


# ----- pacing ------------------------------------------------------------------------------


def going_further_headings(name: str) -> list[str]:
    found = []
    for cell in cells(name):
        first = cell.source.lstrip().split("\n")[0]
        if cell.cell_type == "markdown" and first.startswith("#") and "Going further:" in first:
            found.append(first.split("Going further:")[1].strip())
    return found


@pytest.mark.parametrize(
    ("name", "advanced"),
    [
        ("06", ["stereographic(", "squad_frames(", "align_signs(keys)", "even_speed_frames("]),
        ("07", ["snap_to_rotation(", "np.linalg.eig(", "matrix_power(half_turn_z"]),
        ("08", ["Shepperd's method", "integrate_rate(start, rate, 10.0, steps, method)"]),
    ],
)
def test_advanced_parts_are_going_further_in_the_text_and_the_slides(name, advanced):
    assert going_further_headings(name)
    for marker in advanced:
        holding = [cell for cell in cells(name) if marker in cell.source]
        assert holding, marker
        for cell in holding:
            assert GOING_FURTHER_TAG in cell.metadata.get("tags", []), (name, marker)
    for cell in cells(name):  # no exercise hides in a part a first course skips, but one
        if GOING_FURTHER_TAG in cell.metadata.get("tags", []) and "check(" in cell.source:
            assert "anim-sphere-point" in cell.source


def test_00s_map_lists_every_going_further_section():
    def plain(text: str) -> str:
        text = re.sub(r"\$[^$]*\$", "", text).lower()
        return re.sub(r"^the ", "", text).strip(" ,")

    the_map = plain(markdown("00"))
    for name in ("06", "07", "08"):
        for heading in going_further_headings(name):
            assert plain(heading) in the_map, (name, heading)


def test_08_teaches_local_and_global_increments_before_the_exercise_that_needs_them():
    sources = [cell.source for cell in cells("08")]
    increments = next(n for n, s in enumerate(sources) if "## Local or global increments" in s)
    exercise = next(n for n, s in enumerate(sources) if 'check("practice-body-rate"' in s)
    assert increments < exercise


# ----- worked solutions --------------------------------------------------------------------


def solutions(name: str) -> list[tuple[str, str]]:
    found = []
    for cell in cells(name):
        if "### BEGIN SOLUTION" in cell.source:
            inside = cell.source.split("### BEGIN SOLUTION\n")[1].split("### END SOLUTION")[0]
            exercise = re.search(r'check\("([^"]+)"', cell.source)[1]
            found.append((exercise, inside))
    return found


@pytest.mark.parametrize("name", sorted(MINE))
def test_every_worked_solution_shows_its_working(name):
    for exercise, code in solutions(name):
        lines = [line for line in code.splitlines() if line.strip()]
        steps = [line for line in lines if not line.lstrip().startswith(("#", "answer ="))]
        comments = [line for line in lines if "#" in line]
        assert len(steps) >= 3, (exercise, code)
        assert len(comments) >= 2, (exercise, code)
        assert lines[-1].startswith("answer = "), (exercise, code)
