# quatlesson: the two commands (make lab, make test) and the teacher's helpers.
# Every target builds its own local virtual environment in .venv first.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
# JupyterLab refuses to run as root unless told it is on purpose.
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)
# Strict nbval needs stable output: a fixed hash seed, no outside matplotlib backend.
RUN := env -u MPLBACKEND PYTHONHASHSEED=0

.PHONY: lab teach present test test-notebook notebooks student student-repo slides teacher-slides solutions handout grade venv clean

venv: $(STAMP)

# The environment is rebuilt when pyproject.toml or the pinned versions change.
$(STAMP): pyproject.toml constraints.txt
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "quatlesson needs Python 3.11 or newer, found " + sys.version.split()[0])'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -c constraints.txt -e '.[test,slides,lecture]'
	touch $(STAMP)

# JupyterLab's defaults for the course (no news pop-up, no update check over a projector),
# from jupyter/overrides.json into the venv's own JupyterLab: the user's settings are untouched.
LAB_DEFAULTS := $(VENV)/share/jupyter/lab/settings/overrides.json
$(LAB_DEFAULTS): jupyter/overrides.json $(STAMP)
	mkdir -p $(dir $@)
	cp jupyter/overrides.json $@

# The course's JupyterLab extension, prebuilt (no node at install time), copied where the
# venv's JupyterLab finds extensions: it names the widgets' slider handles, Play buttons and
# live pictures for screen readers (jupyter/labextensions/quatlesson-access).
LAB_EXTENSION_SOURCE := jupyter/labextensions/quatlesson-access
# It is copied under a hidden name (JupyterLab reads none) and then renamed: a server
# already running never sees half of it.
LAB_EXTENSION := $(VENV)/share/jupyter/labextensions/quatlesson-access
LAB_EXTENSION_COPY := $(VENV)/share/jupyter/labextensions/.quatlesson-access.copy
$(LAB_EXTENSION): $(wildcard $(LAB_EXTENSION_SOURCE)/package.json $(LAB_EXTENSION_SOURCE)/static/*) $(STAMP)
	mkdir -p $(dir $@)
	rm -rf $(LAB_EXTENSION_COPY) && cp -R $(LAB_EXTENSION_SOURCE) $(LAB_EXTENSION_COPY)
	rm -rf $@ && mv $(LAB_EXTENSION_COPY) $@

# The learner's edition, built (or updated, never over the learner's changes) in learn/.
# LAB_ARGS adds JupyterLab options, e.g. make lab LAB_ARGS=--port=9999
# jupyter/learner/ switches the live slides off here: a deck a teacher left running is
# saved in the user's Jupyter settings and would otherwise reopen in the learner's page.
# The address printed (and opened) is 00_start_here.ipynb's own, with the token; the page's
# layout is the course's own, kept in learn/.quatlesson/workspaces, not another project's.
LEARNER_CONFIG := JUPYTER_CONFIG_PATH=$(CURDIR)/jupyter/learner$(if $(JUPYTER_CONFIG_PATH),:$(JUPYTER_CONFIG_PATH))
lab: $(STAMP) $(LAB_DEFAULTS) $(LAB_EXTENSION)
	$(BIN)/python -m quatlesson.course.editions learner notebooks learn
	$(RUN) $(LEARNER_CONFIG) $(BIN)/jupyter lab --ServerApp.ip=127.0.0.1 $(ROOT_FLAG) \
	  --ServerApp.root_dir=learn --LabApp.default_url=/lab/tree/00_start_here.ipynb \
	  --LabApp.workspaces_dir=learn/.quatlesson/workspaces $(LAB_ARGS)

# The teacher's edition: notebooks/ itself, with the solutions.
teach: $(STAMP) $(LAB_DEFAULTS) $(LAB_EXTENSION)
	$(RUN) $(BIN)/jupyter lab --ServerApp.ip=127.0.0.1 $(ROOT_FLAG) $(LAB_ARGS) notebooks/00_start_here.ipynb

# The lecture: live slides (jupyterlab-slideshow) of a presenter's copy of the learner's
# edition, in present/: each exercise is posed with `answer = ...` and its worked solution
# shows only when asked for, with solution("id"). Slide metadata is set there for a
# 1280x720 projector (quatlesson/course/presenting.py); notebooks/ is not touched.
present: $(STAMP) $(LAB_DEFAULTS) $(LAB_EXTENSION)
	$(BIN)/python -m quatlesson.course.presenting notebooks present
	$(RUN) $(BIN)/jupyter lab --ServerApp.ip=127.0.0.1 $(ROOT_FLAG) --ServerApp.root_dir=present \
	  --LabApp.default_url=/lab/tree/00_start_here.ipynb \
	  --LabApp.workspaces_dir=present/.quatlesson/workspaces $(LAB_ARGS)

# Every test, spread over 4 pytest-xdist workers (groups: see conftest.py): the browser
# tests mostly wait for a page or a kernel, so 4 keep 2 cores busy. TEST_WORKERS=auto is
# one per core; TEST_WORKERS=0 runs them one after the other, in this one process.
TEST_WORKERS ?= 4
test: $(STAMP) $(LAB_DEFAULTS) $(LAB_EXTENSION)
	$(RUN) $(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadgroup --no-loadscope-reorder --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg tests notebooks

# Only the tests about one notebook, e.g. after editing it (a minute or two; make test
# runs the rest too): make test-notebook NOTEBOOK=03_rotating_a_point
NOTEBOOK_NAME = $(basename $(notdir $(NOTEBOOK)))
test-notebook: $(STAMP) $(LAB_DEFAULTS) $(LAB_EXTENSION)
	@test -n "$(NOTEBOOK)" || { echo "Say which notebook, e.g. make test-notebook NOTEBOOK=03_rotating_a_point"; exit 2; }
	@test -f "notebooks/$(NOTEBOOK_NAME).ipynb" || { echo "No notebook notebooks/$(NOTEBOOK_NAME).ipynb; the notebooks are:"; ls notebooks/*.ipynb; exit 2; }
	$(RUN) $(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadgroup --no-loadscope-reorder --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg tests notebooks -k "$(NOTEBOOK_NAME)"

notebooks: $(STAMP)
	$(RUN) $(BIN)/python tools/execute_notebooks.py notebooks/*.ipynb

# The student's edition of every notebook: solutions removed, none on request, in student/.
student: $(STAMP)
	$(BIN)/python -m quatlesson.course.editions student notebooks student

# The class's repository, for Binder, a JupyterHub or nbgitpuller: the student's edition, a
# student README, only what the notebooks need, the package installed non-editably.
# GRADED/PRACTICE as for make handout.
student-repo: $(STAMP)
	$(BIN)/python -m quatlesson.course.student_repo notebooks student-repo $(HANDOUT_CHOICE)

# The decks to post: a static reveal.js deck per notebook of the student's edition, so no
# solution is on any slide, in slides/ (works offline).
slides: student
	$(RUN) $(BIN)/python tools/build_slides.py student slides

# The teacher's decks, WITH the solutions: for the lecture hall only, never to post.
teacher-slides: $(STAMP)
	$(RUN) $(BIN)/python tools/build_slides.py notebooks slides-teacher

# The worked solutions as web pages, in solutions/: to release after the deadline.
# STUDENTS="alice bob", ROSTER=file (one a line) or SUBMISSIONS=folder add each student's own
# numbers' solutions, in solutions/students/<student>/ (a page there that differs is kept aside).
solutions: $(STAMP)
	$(RUN) $(BIN)/python tools/build_slides.py --solutions notebooks solutions \
	  $(if $(STUDENTS),--students "$(STUDENTS)") $(if $(ROSTER),--roster "$(ROSTER)") \
	  $(if $(SUBMISSIONS),--submissions "$(SUBMISSIONS)")

# One archive for students: the student notebooks, the package, the environment files.
# Graded notebooks (default 09_problem_set) ship without their checkers' answers; choose with
# make handout GRADED="09_problem_set 00_start_here" or PRACTICE=09_problem_set
HANDOUT_CHOICE = $(if $(GRADED),--graded $(GRADED)) $(if $(PRACTICE),--practice $(PRACTICE))
handout: student
	$(BIN)/python tools/make_handout.py student handout $(HANDOUT_CHOICE)

# Grade handed-in notebooks: make grade SUBMISSIONS=folder [GRADES=grades] [GRADE_ARGS=--jobs=2]
# Each runs in a sandbox (bubblewrap); GRADED/PRACTICE as given to make handout.
grade: $(STAMP)
	$(RUN) $(BIN)/python -m quatlesson.course.grade $(SUBMISSIONS) --grades $(or $(GRADES),grades) $(HANDOUT_CHOICE) $(GRADE_ARGS)

clean:
	rm -rf $(VENV) student present slides slides-teacher solutions handout
