"""What the generators of ``lessons`` and ``problem_set`` draw their numbers from: the
coordinate axes, the diagonals, small whole points, the angles of the plane; and the two
steps every generator takes, drawing each number from its list (:func:`choose_each`) and
registering the exercise's generator (:func:`add_generator`).

Nothing here judges an answer, so this module may go to students with the generators.
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Callable, Sequence

from quatlesson.exercises.variants.seeds import Generator, Numbers, register

X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
#: The three coordinate axes, x, y, z.
COORDINATE_AXES = [X, Y, Z]
#: The eight diagonals (±1, ±1, ±1), as written (not normalised).
DIAGONALS = list(itertools.product((1, -1), repeat=3))
#: Angles of the plane, multiples of 30° or 45° that are no multiple of 90° (a quarter turn
#: is a named mistake, and a half turn is the same both ways round).
PLANE_ANGLES = [30, 45, 60, 120, 135, 150, 210, 225, 240, 300, 315, 330]
#: (1, 2, 3) in any order with any signs: three different, non-zero whole parts, so no such
#: point lies on a coordinate axis or a diagonal.
SCRAMBLED_POINTS = [
    tuple(sign * c for sign, c in zip(signs, order))
    for order in itertools.permutations((1, 2, 3))
    for signs in itertools.product((1, -1), repeat=3)
]


def choose_each(**choices: Sequence) -> Callable[[random.Random], dict]:
    """A generator's draw that picks each number from its own list, in the order named.

    The order matters: each pick takes the random generator's next number, so a variant's
    numbers are the same as long as the names keep their order.

    Examples
    --------
    >>> draw = choose_each(point=[(1, 2), (2, 1)], degrees=(90, 270))
    >>> numbers = draw(random.Random(1))
    >>> sorted(numbers), numbers["degrees"] in (90, 270)
    (['degrees', 'point'], True)
    >>> draw(random.Random(1)) == numbers  # one seed, one variant
    True
    """

    def draw(rng: random.Random) -> dict:
        return {name: rng.choice(options) for name, options in choices.items()}

    return draw


def add_generator(
    exercise_id: str,
    fixed: Numbers,
    draw: Callable[[random.Random], dict],
    task: Callable[[Numbers], str],
) -> Generator:
    """Register the generator of ``exercise_id``: its ``fixed`` numbers (seed 0, the
    notebook's own), its ``draw`` of other numbers, and its ``task`` text from numbers.

    Examples
    --------
    >>> import quatlesson.exercises.variants
    >>> from quatlesson.exercises.variants import generators
    >>> add_generator("rotate-2d", {}, choose_each(), str)
    Traceback (most recent call last):
    ...
    ValueError: exercise 'rotate-2d' has a generator already
    >>> generators()["rotate-2d"].fixed
    {'point': (1, 2), 'degrees': 90}
    """
    return register(Generator(exercise_id, fixed, draw, task))
