"""The half of quatlesson that treats the notebooks as documents.

The rest of the package is what the notebooks import to teach (quaternions, plots, widgets,
checkers). This sub-package works *on* the notebooks: it builds the course's editions from
``notebooks/`` (:mod:`quatlesson.course.editions`, behind ``make lab``, ``make teach`` and
``make student``) and grades handed-in work (``make grade``).
"""
