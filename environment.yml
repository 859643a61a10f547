# The conda (Anaconda) and Binder environment of the course.
# The same packages as pyproject.toml (and jsonschema, held back), at the versions pinned
# in constraints.txt, so conda users see the outputs the notebooks store. repo2docker
# (Binder, JupyterHub) reads this file and then runs postBuild, which installs the
# quatlesson package itself.
#   conda env create -f environment.yml
#   conda activate quatlesson
#   pip install --no-deps -e .
name: quatlesson
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  # the course
  - numpy=2.4.6
  - matplotlib=3.11.2
  - ipywidgets=8.1.9
  - ipympl=0.10.0
  - ipykernel=7.4.0
  - jupyterlab=4.6.7
  # not a dependency of the course's own: a newer jsonschema adds a second to every
  # JupyterLab start (see constraints.txt)
  - jsonschema=4.23.0
  # the tests
  - pytest=9.2.0
  - pytest-xdist=3.9.0
  - nbval=0.11.0
  - hypothesis=6.173.2
  - scipy=1.17.1
  - ruff=0.17.7
  - pip:
      # not packaged for conda: installed from PyPI
      # the lecture: live slides with working widgets (make teach), and RISE
      - jupyterlab-slideshow==0.3.4
      - jupyterlab-rise==0.43.1
      - playwright==1.66.0
      # axe-core for the browser tests' accessibility checks (WCAG 2.1 AA)
      - axe-playwright-python==0.1.8
      # the build plan of make student-repo's folder (Binder, JupyterHub), tested without Docker
      - jupyter-repo2docker==2026.4.0
      # make slides: offline reveal.js and MathJax files for the decks
      - sphinx-revealjs==3.2.1
      - jupyter-server-mathjax==0.2.6
