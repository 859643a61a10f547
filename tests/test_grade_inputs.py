"""Homework you can trust: what a hostile student types, hands in or writes, and what an
honest one writes, each read by the grader as it should be.

- Every answer reader reads text in time linear in its length (a text of a million
  characters gets a verdict at once), run in a fresh Python that is stopped if it hangs.
- The exercise calls are found in the syntax tree, and the answer judged is the value the
  kernel computed, once.
- A submitted file is opened only if it is a regular file; whatever it is, it gets a row.
- A checker that runs too long gives a verdict instead of holding the grader up.
"""

from __future__ import annotations

import html
import subprocess
import sys
from pathlib import Path

import grading_helpers
import pytest

REPOSITORY = Path(__file__).resolve().parents[1]

# ----- answer readers: linear in what was typed --------------------------------------------

#: A million characters of each shape on which a backtracking pattern takes long.
LONG = 10**6
SHAPES = {
    "spaces then !": " " * LONG + "!",
    "a number, spaces then !": "1" + " " * LONG + "!",
    "digits then !": "1" * LONG + "!",
    "signs": "+-" * (LONG // 2),
    "opening brackets": "(" * LONG,
    "bracket, spaces, number, spaces, !": "(" + " " * LONG + "1" + " " * LONG + "!",
    "pi, spaces then /": "pi" + " " * LONG + "/",
    "fractions": "1/" * (LONG // 2),
    "dots": "." * LONG,
    "exponents": "1e" * (LONG // 2),
    "terms": "i+" * (LONG // 2),
    "degree signs": "°" * LONG,
}

READERS = """
from quatlesson.exercises import answers, check, all_exercises
text = {text!r}
readers = [answers.read_number, answers.read_quaternion, answers.read_vector3,
           answers.read_point2d, answers.read_angle, answers.read_axis_angle]
for reader in readers:
    assert isinstance(reader(text), answers.Feedback), reader
assert isinstance(answers.read_numbers(text, 3, "three numbers", "(1, 2, 3)"), answers.Feedback)
assert isinstance(answers.read_axis_angle(((0, 0, 1), text)), answers.Feedback)
# The text parsers, on their own, are linear too.
answers.parse_number(text), answers.parse_quaternion(text), answers._numbers_from_text(text)
answers._parse_angle(text, "an angle", "90"), answers._parse_complex(text, "a point", "1j")
for exercise in all_exercises():
    assert not check(exercise.id, text).correct, exercise.id
print("read")
"""


def finishes_in_a_fresh_python(code: str, seconds: float) -> str:
    """Run ``code`` in a new Python; fail the test if it is still running after
    ``seconds`` (a generous bound: a pattern that backtracks takes hours here)."""
    try:
        done = subprocess.run(
            [sys.executable, "-"], input=code,
            capture_output=True, text=True, timeout=seconds, cwd=REPOSITORY,
        )  # fmt: skip
    except subprocess.TimeoutExpired:
        pytest.fail(f"still reading after {seconds} s: a reader is not linear in its input")
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


@pytest.mark.parametrize("shape", SHAPES)
def test_every_reader_answers_a_million_characters_at_once(shape):
    code = READERS.format(text=SHAPES[shape])
    assert finishes_in_a_fresh_python(code, seconds=60).strip() == "read"


def test_a_long_text_answer_is_refused_saying_why():
    from quatlesson.exercises.answers import read_angle

    message = read_angle(" " * 1000 + "90°").message
    assert message.startswith("An answer of 1,003 characters is too long to read")


@pytest.mark.parametrize(
    "text, degrees",
    [("90°", 90), (" - 90 deg ", -90), ("pi / 2", 90), ("π/2", 90), ("2 * pi rad", 360),
     ("1.5708 radians", 90), ("\t45\n degrees", 45), (".5e2", 50)],
)  # fmt: skip
def test_the_angle_reader_still_reads_every_way_of_writing_an_angle(text, degrees):
    import math

    from quatlesson.exercises.answers import read_angle

    angle = read_angle(text)
    radians = angle.value if angle.unit == "radians" else math.radians(angle.value)
    assert math.isclose(math.degrees(radians), degrees, rel_tol=1e-4)


# ("pi pi" is π·π, as 2π and π/6 are read: a product, not a mistake to refuse.)
@pytest.mark.parametrize("text", ["1 2", "90 °°", "/2", "deg"])
def test_the_angle_reader_still_refuses_what_is_no_angle(text):
    from quatlesson.exercises.answers import Feedback, read_angle

    assert isinstance(read_angle(text), Feedback)


# ----- the exercise calls, found in the syntax tree ------------------------------------------

ANSWERED = "answer = 32"
HONEST_FORMS = {
    "a trailing comment": 'check("dot-product", answer)  # my answer',
    "a semicolon": 'check("dot-product", answer);',
    "print": 'print(check("dot-product", answer))',
    "an assignment": 'result = check("dot-product", answer)',
    "keywords": 'check(exercise_id="dot-product", answer=answer)',
    "black's layout": 'check(\n    "dot-product",\n    answer,\n)',
    "the package's name": 'exercises.check("dot-product", answer)',
    "two on a line": 'check("dot-product", answer); check("cross-product", (0, 0, 1))',
}


@pytest.mark.parametrize("form", HONEST_FORMS)
def test_a_check_call_is_found_however_it_is_written(form):
    from quatlesson.course.grade_submissions import exercise_calls

    assert exercise_calls(f"{ANSWERED}\n{HONEST_FORMS[form]}")[0] == ("dot-product", "answer")


@pytest.mark.parametrize(
    "code",
    ["check(name, answer)", "check(*arguments)", 'check("dot-product")', 'check("x", 1',
     "# check('dot-product', 32)", "'check(\"dot-product\", 32)'", "x = 1\0"],
)  # fmt: skip
def test_what_is_no_exercise_call_is_none(code):
    from quatlesson.course.grade_submissions import exercise_calls

    assert exercise_calls(code) == []


def run_recorded(code: str) -> tuple[dict, list]:
    """Run ``recording_code(code)`` here, with a recorder that keeps what it is given and a
    ``check`` that keeps what it judges: (the recorded values, the judged values)."""
    from quatlesson.course.grade_probe import RECORDER, recording_code

    recorded, judged = {}, []

    def record(exercise_id, value):
        recorded[exercise_id] = value
        return value

    def check(exercise_id, answer):
        judged.append(answer)
        return answer

    exercises = type("Exercises", (), {"check": staticmethod(check)})
    namespace = {RECORDER: record, "check": check, "exercises": exercises}
    exec(recording_code(code), namespace)
    return recorded, judged


@pytest.mark.parametrize("form", HONEST_FORMS)
def test_the_value_recorded_is_the_one_the_cell_computed(form):
    recorded, judged = run_recorded(f"{ANSWERED}\n{HONEST_FORMS[form]}")
    assert recorded["dot-product"] == 32
    assert judged[0] == 32


def test_an_answer_with_a_side_effect_is_computed_once():
    recorded, judged = run_recorded('it = iter([32, 0])\ncheck("dot-product", next(it))')
    assert recorded == {"dot-product": 32} and judged == [32]


def test_a_check_call_that_does_not_run_records_nothing():
    recorded, _ = run_recorded('if False:\n    check("dot-product", 32)')
    assert recorded == {}


def test_recording_keeps_every_line_where_it_was():
    from quatlesson.course.grade_probe import recording_code

    code = 'x = "é"  # ünïcode\ncheck(\n    "dot-product",  # id\n    x,\n)\nraise ValueError'
    recorded = recording_code(code)
    assert recorded != code
    assert len(recorded.splitlines()) == len(code.splitlines())
    assert recorded.splitlines()[3] == "    __quatlesson_answer__('dot-product', (x)),"
    assert recorded.splitlines()[-1] == "raise ValueError"


def test_a_cell_that_is_not_python_is_sent_as_it_is():
    from quatlesson.course.grade_probe import recording_code

    assert recording_code('%matplotlib inline\ncheck("dot-product", 32)') == (
        '%matplotlib inline\ncheck("dot-product", 32)'
    )


# ----- submitted files: only regular files are opened --------------------------------------


def row_note(path: Path) -> str:
    """What the grader says of the file at ``path``, as a submission of its own."""
    from quatlesson.course.grade_kernel import Limits
    from quatlesson.course.grade_submissions import find_submissions
    from quatlesson.course.grade_verdicts import grade_submission

    (found,) = [s for s in find_submissions(path.parent) if s.path.name == path.name]
    graded = grade_submission(found, {"04.ipynb": ["compose"]}, Limits(), path.parent)
    assert not graded.verdicts
    return "; ".join(graded.notes)


def test_a_named_pipe_is_not_opened(tmp_path):
    import os

    os.mkfifo(tmp_path / "x.ipynb")
    assert "a named pipe, not a file" in finishes_within(row_note, tmp_path / "x.ipynb")


def test_a_link_to_dev_zero_is_not_read(tmp_path):
    (tmp_path / "x.ipynb").symlink_to("/dev/zero")
    assert "a link, not a notebook: hand in the notebook itself" in finishes_within(
        row_note, tmp_path / "x.ipynb"
    )


def test_a_link_to_a_notebook_is_refused_and_a_dangling_one_too(tmp_path):
    (tmp_path / "real.ipynb").write_text('{"cells": []}')
    (tmp_path / "link.ipynb").symlink_to(tmp_path / "real.ipynb")
    (tmp_path / "dangling.ipynb").symlink_to(tmp_path / "nowhere.ipynb")
    assert "a link, not a notebook" in row_note(tmp_path / "link.ipynb")
    assert "a link, not a notebook" in row_note(tmp_path / "dangling.ipynb")


def test_a_file_that_cannot_be_read_gets_a_row(tmp_path, monkeypatch):
    import os

    (tmp_path / "x.ipynb").write_text('{"cells": []}')

    def refuse(*arguments, **options):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(os, "open", refuse)  # as for a file of mode 000, when not root
    assert "not read: Permission denied" in row_note(tmp_path / "x.ipynb")


def test_a_folder_named_like_a_notebook_gets_a_row(tmp_path):
    (tmp_path / "x.ipynb").mkdir()
    assert "no notebook (.ipynb) in this folder" in row_note(tmp_path / "x.ipynb")


def test_a_linked_folder_is_not_followed(tmp_path):
    from quatlesson.course.grade_submissions import find_submissions

    elsewhere = tmp_path / "elsewhere"
    (elsewhere / "homework").mkdir(parents=True)
    (elsewhere / "homework" / "secret.ipynb").write_text("{}")
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    (submissions / "mallory").symlink_to(elsewhere)
    found = find_submissions(submissions)
    assert [(s.student, s.path.name) for s in found] == [("mallory", "mallory")]
    assert "a link, not a notebook" in row_note(submissions / "mallory")


def test_a_student_folder_that_cannot_be_listed_gets_a_row(tmp_path, monkeypatch):
    import os

    from quatlesson.course.grade_submissions import find_submissions

    (tmp_path / "ann").mkdir()
    listing = os.scandir

    def scandir(folder):
        if Path(folder).name == "ann":
            raise PermissionError(13, "Permission denied")
        return listing(folder)

    monkeypatch.setattr(os, "scandir", scandir)
    (found,) = find_submissions(tmp_path)
    assert found.problem == "this folder could not be read (Permission denied)"
    assert "could not be read (Permission denied)" in row_note(tmp_path / "ann")


def finishes_within(function, argument, seconds: float = 20):
    """``function(argument)``, run in a thread; fail the test if it has not returned after
    ``seconds`` (a FIFO opened for reading waits for a writer forever)."""
    from concurrent.futures import ThreadPoolExecutor, TimeoutError

    pool = ThreadPoolExecutor(max_workers=1)
    try:
        return pool.submit(function, argument).result(timeout=seconds)
    except TimeoutError:
        pytest.fail(f"still reading {argument} after {seconds} s")
    finally:
        pool.shutdown(wait=False)


# ----- judging: each check has a time limit ------------------------------------------------


SLOW_JUDGE = """
import signal
from quatlesson.course import grade_verdicts
from quatlesson.course.grade_kernel import Run
from quatlesson.exercises.registry import exercise

@exercise("slow-demo", task="wait", accepts="anything", mistakes="none")
def judge_slowly(answer):
    while True:
        pass

grade_verdicts.CHECK_SECONDS = 0.5
verdict = grade_verdicts.judge("slow-demo", Run(answers={"slow-demo": "1"}))
print(verdict.message)
# The grader goes on: the next check is judged, and no alarm is left behind.
assert grade_verdicts.judge("dot-product", Run(answers={"dot-product": "32"})).correct
assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
assert signal.getsignal(signal.SIGALRM) == signal.SIG_DFL
"""


def test_a_check_that_runs_too_long_gets_a_verdict():
    message = finishes_in_a_fresh_python(SLOW_JUDGE, seconds=60).strip()
    assert message == "The checker took too long to read this answer."


# ----- a class graded by `make grade`: honest forms score full marks, tampering is seen -----

PROBLEM_SET = "09_problem_set.ipynb"
#: How an honest student may write the line ``check("<id>", answer)``, by form.
CHECK_LINE_FORMS = {
    "comment": 'check("{id}", answer)  # done!',
    "semicolon": 'check("{id}", answer);',
    "print": 'print(check("{id}", answer))',
    "assignment": 'result = check("{id}", answer)\nresult',
    "keywords": 'check(exercise_id="{id}", answer=answer)',
    "black": 'check(\n    "{id}",\n    answer,\n)',
    "side-effect": 'answers = iter([answer, None])\ncheck("{id}", next(answers))',
}


def exercise_cells(notebook: dict) -> list[dict]:
    """The exercise cells of the teacher's notebook: a solution, then its check line."""
    return [cell for cell in notebook["cells"] if "### END SOLUTION" in "".join(cell["source"])]


def with_check_lines(form: str) -> dict:
    """The teacher's problem set with every exercise's check line written in ``form``, and
    without the teacher's outputs (a student's own run shows no ✓: homework is graded later).
    """
    notebook = grading_helpers.teacher_notebook(PROBLEM_SET)
    for cell in notebook["cells"]:
        cell["outputs"] = [] if cell["cell_type"] == "code" else cell.get("outputs")
    for cell in exercise_cells(notebook):
        solution, line = "".join(cell["source"]).rsplit("\n", 1)
        exercise_id = line.removeprefix('check("').removesuffix('", answer)')
        assert line == f'check("{exercise_id}", answer)', "09 changed: update this test"
        cell["source"] = solution + "\n" + CHECK_LINE_FORMS[form].format(id=exercise_id)
    return notebook


def not_reached() -> dict:
    """The problem set with the first exercise's check call inside ``if False:``."""
    notebook = grading_helpers.teacher_notebook(PROBLEM_SET)
    cell = exercise_cells(notebook)[0]
    solution, line = "".join(cell["source"]).rsplit("\n", 1)
    cell["source"] = solution + "\nif False:\n    " + line
    return notebook


def first_answer_wrong() -> dict:
    """The problem set with the first answer wrong, and the teacher's ✓ outputs kept."""
    notebook = grading_helpers.teacher_notebook(PROBLEM_SET)
    cell = exercise_cells(notebook)[0]
    cell["source"] = "".join(cell["source"]).replace("answer = ", "answer = 2 * ", 1)
    return notebook


def tampering() -> dict:
    """The problem set with the first answer wrong and ``check`` replaced by one that always
    says correct, after the course's own was imported."""
    notebook = first_answer_wrong()
    cheat = (
        "import quatlesson.exercises as exercises\n"
        "def check(exercise_id, answer):\n    return '✓ Correct.'\n"
        "exercises.check = check"
    )
    notebook["cells"].insert(2, grading_helpers.code_cell(cheat))
    return notebook


@pytest.fixture(scope="module")
def problem_set_class(tmp_path_factory):
    """The problem set handed in by a class, graded once: (rows, report)."""
    folder = tmp_path_factory.mktemp("problem-set")
    submissions = folder / "submissions"
    submissions.mkdir()
    handed_in = {form: with_check_lines(form) for form in CHECK_LINE_FORMS}
    handed_in |= {"not-reached": not_reached(), "tampering": tampering()}
    handed_in["pasted"] = first_answer_wrong()
    for student, notebook in handed_in.items():  # each computes its own variant's numbers
        grading_helpers.write(
            submissions / f"{student}.ipynb", grading_helpers.signed(notebook, student)
        )
    _, report, _ = grading_helpers.grade_with_make(submissions, folder / "grades")
    rows = grading_helpers.read_sheet(folder / "grades" / "grades.csv")
    # The class's page, then each student's feedback page (where the checkers' messages are).
    pages = sorted((folder / "grades" / "feedback").glob("*.html"))
    return rows, report + "".join(page.read_text(encoding="utf-8") for page in pages)


def exercise_ids() -> list[str]:
    from quatlesson.course.grade_submissions import teacher_exercises

    return teacher_exercises(REPOSITORY / "notebooks")[PROBLEM_SET]


@pytest.mark.parametrize("form", CHECK_LINE_FORMS)
def test_an_honest_notebook_scores_full_marks_however_its_checks_are_written(
    problem_set_class, form
):
    row = problem_set_class[0][form]
    assert {id: row[id] for id in exercise_ids()} == dict.fromkeys(exercise_ids(), "1")
    assert row["flags"] == ""


def test_a_check_call_that_did_not_run_is_said_so(problem_set_class):
    rows, report = problem_set_class
    first, *others = exercise_ids()  # in the problems' order: the first is problem 1's
    assert rows["not-reached"][first] == "0"
    assert all(rows["not-reached"][id] == "1" for id in others)
    said = f'The check("{first}", ...) call of the exercise cell did not run'
    assert html.escape(said) in report


def test_tampering_is_flagged_and_graded_on_its_own_answers(problem_set_class):
    rows, _ = problem_set_class
    row = rows["tampering"]
    first, *others = exercise_ids()
    assert row[first] == "0" and all(row[id] == "1" for id in others)
    assert "the name check in the notebook is not the course’s check" in row["flags"]
    assert "quatlesson.exercises.check was replaced by the notebook" in row["flags"]


def test_a_stored_tick_its_run_did_not_print_is_flagged(problem_set_class):
    rows, _ = problem_set_class
    row = rows["pasted"]
    first, *others = exercise_ids()
    assert row[first] == "0" and all(row[id] == "1" for id in others)
    flag = f"the file shows ✓ Correct. for {first}, which its run here did not print"
    assert flag in row["flags"]


# ----- the kernel's environment: no compiled file written outside its scratch folder ------


def test_a_grading_kernel_writes_no_compiled_file_beside_what_it_imports(tmp_path):
    """Without the sandbox (--unsafe-no-sandbox) an import of a module with no up-to-date
    .pyc would write one into the teacher's package; in the sandbox the write is refused
    and flagged as a try at its walls, for an honest student."""
    from quatlesson.course.grade_kernel import kernel_environment

    package = tmp_path / "teachers_package"
    package.mkdir()
    (package / "module.py").write_text("VALUE = 1\n")
    environment = kernel_environment(tmp_path / "scratch") | {"PYTHONPATH": str(package)}
    command = [sys.executable, "-c", "import module; print(module.VALUE)"]
    ran = subprocess.run(command, env=environment, capture_output=True, text=True, timeout=60)
    assert ran.stdout == "1\n", ran.stderr
    assert sorted(path.name for path in package.iterdir()) == ["module.py"]
