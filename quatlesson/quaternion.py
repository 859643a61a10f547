"""Quaternions: the numbers ``w + xi + yj + zk`` and the 3D rotations they make.

Conventions used everywhere in the course:

* scalar first: ``Quaternion(w, x, y, z)`` is ``w + xi + yj + zk``;
* Hamilton's rules: ``i*i = j*j = k*k = -1`` and ``i*j = k``, ``j*k = i``, ``k*i = j``;
* right-handed axes, active rotations: ``q`` turns the point, ``p' = q p q*``;
* "first q1, then q2" is the single quaternion ``q2 * q1``;
* angles in radians, with ``degrees=True`` wherever a student types an angle.

Nothing here ever changes a quaternion after it is made, and nothing is normalised behind
your back: where a unit quaternion is needed, a non-unit one is refused with a message.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Iterator, Sequence
from fractions import Fraction
from numbers import Rational, Real

import numpy as np

#: How far ``|q|`` may be from 1 for ``q`` to count as a unit quaternion (a rotation).
#: Small enough that the sample question's rounded ``0.707 + 0.707j`` (norm 0.99985) is
#: refused until you call ``normalized()``, large enough for ordinary float round-off.
UNIT_TOLERANCE = 1e-6

#: How far ``M.T @ M`` may be from the identity (in its largest entry) for ``M`` to count
#: as a rotation matrix. Large enough for a rotation matrix printed to 4 decimals, as the
#: notebooks print them (rounding each entry by up to 5e-5 moves ``M.T @ M`` by up to
#: 3e-4), small enough to refuse a stretched or sheared matrix. Further off, snap it
#: first: ``Quaternion.from_matrix(snap_to_rotation(M))`` (``quatlesson.alternatives``).
MATRIX_TOLERANCE = 1e-3

#: What a parameter ``t`` is, in the messages that refuse a ``t`` such as ``'0.5'``.
T_WANTED = "a number, usually between 0 and 1"

#: What an angle is, in the messages that refuse an angle such as ``'90'``.
ANGLE_WANTED = "a real number: the angle in radians (or in degrees with degrees=True)"


def _text_error(name: str, text: str, wanted: str) -> TypeError:
    """The error for a number typed as text, such as ``'0.5'`` instead of ``0.5``."""
    try:
        float(text)
    except ValueError:
        advice = "give a number, such as 0.5, without quotes"
    else:
        advice = f"write {text.strip()} without quotes"
    return TypeError(f"{name} must be {wanted}, got the text {text!r}: {advice}")


def _not_finite_error(name: str, value: object) -> ValueError:
    """The error for NaN or infinity, which no rotation or turn can be made from."""
    return ValueError(
        f"{name} must be a finite number, got {value!r}: NaN and infinity are not numbers "
        "a quaternion can hold. Look for the step that made it (a division by zero, an "
        "overflow) and give an ordinary number instead."
    )


def _as_real(value: object, name: str) -> Real:
    """Return ``value`` as a plain Python real number, or raise a clear error.

    Ints and fractions are kept exact; NaN and infinity are refused.
    """
    if isinstance(value, str):
        raise _text_error(name, value, "a real number")
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be a real number, got the boolean {value!r}")
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        value = float(value)
    if isinstance(value, float) and not math.isfinite(value):
        raise _not_finite_error(name, value)
    if isinstance(value, Real):
        return value
    raise TypeError(
        f"{name} must be a real number (int, float or Fraction), "
        f"got {value!r} of type {type(value).__name__}"
    )


def _number(value: object, name: str, wanted: str = "a number") -> float:
    """``value`` as a finite float: for a parameter ``t``, an angle, a time step.

    Text (``'0.5'``) is a TypeError and NaN or infinity a ValueError, in every function.
    ``wanted`` says what the number is, e.g. ``"a number, usually between 0 and 1"``.
    """
    if isinstance(value, str):
        raise _text_error(name, value, wanted)
    if not _is_real(value):
        raise TypeError(f"{name} must be {wanted}, got {value!r} of type {type(value).__name__}")
    try:
        number = float(value)
    except OverflowError:
        raise ValueError(f"{name} = {value} is too large: give {wanted}") from None
    if not math.isfinite(number):
        raise _not_finite_error(name, value)
    return number


def _whole_number(value: object, name: str, minimum: int = 0) -> int:
    """``value`` as an int of at least ``minimum``: for a count of steps, frames, points."""
    wanted = f"a whole number >= {minimum}"
    if isinstance(value, str):
        raise _text_error(name, value, wanted)
    if not _is_real(value):
        raise TypeError(f"{name} must be {wanted}, such as 3, got {value!r}")
    if not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be {wanted}, got {value!r}")
    return int(value)


def _contains_text(values: object) -> bool:
    """True for text, or numbers given with some of them as text, such as ``['1', 2]``.

    numpy would quietly read ``np.asarray(['0.5'], dtype=float)`` as 0.5; the package
    refuses text everywhere instead, so that every function treats it alike.
    """
    if isinstance(values, str):
        return True
    try:
        raw = np.asarray(values)
    except ValueError:  # rows of different lengths: not text, and refused later
        return False
    if raw.dtype.kind in "US":
        return True
    return raw.dtype.kind == "O" and any(isinstance(item, str) for item in raw.flat)


def _number_array(values: object, name: str, wanted: str = "numbers") -> np.ndarray:
    """``values`` as a float array of finite numbers, or a clear error naming ``name``."""
    if _contains_text(values):
        raise TypeError(
            f"{name} must be {wanted}, got text: {values!r}. Write the numbers without quotes."
        )
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be {wanted}, got {values!r}") from None
    if not np.all(np.isfinite(array)):
        raise ValueError(
            f"{name} must be finite {wanted}, got NaN or infinity in {values!r}: "
            "replace it with an ordinary number"
        )
    return array


def _divide(value: Real, divisor: Real) -> Real:
    """Divide, keeping exact numbers exact: 1 / 2 gives Fraction(1, 2), 4 / 2 gives 2."""
    if isinstance(value, Rational) and isinstance(divisor, Rational):
        result = Fraction(value) / Fraction(divisor)
        return int(result) if result.denominator == 1 else result
    return value / divisor


def _format_number(value: Real) -> str:
    """A readable form of one coefficient: ints and fractions exact, floats to 6 digits."""
    if isinstance(value, float):
        text = f"{value:.6g}"
        return "0" if text == "-0" else text
    return str(value)


class Quaternion:
    """The quaternion ``w + xi + yj + zk``, stored scalar first.

    Parameters
    ----------
    w, x, y, z : real numbers
        The scalar part ``w`` and the coefficients of ``i``, ``j`` and ``k``. They are kept
        as given: ints and ``fractions.Fraction`` stay exact, floats stay floats (numpy
        scalars become the matching Python number).

    Notes
    -----
    A quaternion never changes after it is made, so it can be a dict key or set member.

    Examples
    --------
    >>> from quatlesson import Quaternion, i, j, k
    >>> q = Quaternion(1, 2, 3, 4)
    >>> print(q)
    1 + 2i + 3j + 4k
    >>> q == 1 + 2*i + 3*j + 4*k
    True
    >>> print(i * j, j * i)
    k -k
    """

    __slots__ = ("w", "x", "y", "z")

    w: Real
    x: Real
    y: Real
    z: Real

    def __init__(self, w: Real = 0, x: Real = 0, y: Real = 0, z: Real = 0) -> None:
        for name, value in zip("wxyz", (w, x, y, z)):
            object.__setattr__(self, name, _as_real(value, name))

    @classmethod
    def _make(cls, w: Real, x: Real, y: Real, z: Real) -> Quaternion:
        """Build from components already known to be real numbers (skips the checks)."""
        q = object.__new__(cls)
        object.__setattr__(q, "w", w)
        object.__setattr__(q, "x", x)
        object.__setattr__(q, "y", y)
        object.__setattr__(q, "z", z)
        return q

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(
            "a Quaternion cannot be changed after it is made; build a new one instead, "
            "e.g. Quaternion(w, x, y, z)"
        )

    def __delattr__(self, name: str) -> None:
        raise AttributeError("a Quaternion cannot be changed after it is made")

    def __reduce__(self) -> tuple:
        return (Quaternion, (self.w, self.x, self.y, self.z))

    # ----- building from points -------------------------------------------------------

    @classmethod
    def from_point(cls, point: Sequence[Real]) -> Quaternion:
        """The pure quaternion ``p_x i + p_y j + p_z k`` of a 3D point.

        Examples
        --------
        >>> print(Quaternion.from_point((1, 0, 2)))
        i + 2k
        """
        values = _vector3(point, "point")
        return cls(0, *values)

    # ----- parts ------------------------------------------------------------------------

    @property
    def scalar(self) -> Real:
        """The scalar part ``w``."""
        return self.w

    @property
    def vector(self) -> np.ndarray:
        """The vector part ``(x, y, z)`` as a float array (the point of a pure quaternion).

        Examples
        --------
        >>> Quaternion(1, 2, 3, 4).vector
        array([2., 3., 4.])
        """
        return np.array([self.x, self.y, self.z], dtype=float)

    def is_zero(self) -> bool:
        """True only for the zero quaternion ``0 + 0i + 0j + 0k``, not for tiny ones.

        Examples
        --------
        >>> Quaternion(0, 0, 0, 0).is_zero(), Quaternion(1e-200, 0, 0, 0).is_zero()
        (True, False)
        """
        return self.w == 0 and self.x == 0 and self.y == 0 and self.z == 0

    def is_pure(self) -> bool:
        """True when the scalar part is zero, as for a quaternion that stands for a point."""
        return self.w == 0

    def __iter__(self) -> Iterator[Real]:
        """The components in order ``w, x, y, z``, so ``tuple(q)`` works."""
        return iter((self.w, self.x, self.y, self.z))

    def to_array(self) -> np.ndarray:
        """The components ``[w, x, y, z]`` as a float array.

        Examples
        --------
        >>> Quaternion(1, 2, 3, 4).to_array()
        array([1., 2., 3., 4.])
        """
        return np.array([self.w, self.x, self.y, self.z], dtype=float)

    # ----- other storage orders ---------------------------------------------------------

    def to_xyzw(self) -> np.ndarray:
        """The components scalar LAST, ``[x, y, z, w]``, as a float array.

        This is the order of scipy's ``Rotation.from_quat`` / ``as_quat``, of ROS's
        ``geometry_msgs/Quaternion``, of Unity's ``new Quaternion(x, y, z, w)`` and of
        Eigen's ``q.coeffs()``. (Eigen's *constructor* ``Quaternion(w, x, y, z)`` takes
        the scalar first, as this course does.) Only the order changes: the numbers are
        the same quaternion.

        Examples
        --------
        >>> Quaternion(0.1, 0.5, 0.5, 0.7).to_xyzw()
        array([0.5, 0.5, 0.7, 0.1])
        """
        return np.array([self.x, self.y, self.z, self.w], dtype=float)

    @classmethod
    def from_xyzw(cls, values: Sequence[Real]) -> Quaternion:
        """The quaternion whose components are given scalar LAST, ``[x, y, z, w]``.

        Use it to read what scipy's ``as_quat()``, a ROS message or Eigen's ``coeffs()``
        gives. Nothing is normalised: the four numbers are kept as they are.

        Raises
        ------
        ValueError
            When ``values`` is not exactly 4 finite numbers.

        Examples
        --------
        >>> print(Quaternion.from_xyzw([0.5, 0.5, 0.7, 0.1]))
        0.1 + 0.5i + 0.5j + 0.7k
        """
        if isinstance(values, Quaternion):
            raise TypeError(
                "from_xyzw reads 4 numbers in the order [x, y, z, w], not a Quaternion "
                "(which is already in the course's form)"
            )
        x, y, z, w = _finite_numbers(values, "from_xyzw needs", "[x, y, z, w]")
        return cls._make(w, x, y, z)

    # ----- arithmetic -------------------------------------------------------------------

    def __add__(self, other: object) -> Quaternion:
        if isinstance(other, Quaternion):
            return Quaternion._make(
                self.w + other.w, self.x + other.x, self.y + other.y, self.z + other.z
            )
        if _is_real(other):
            w = self.w + _as_real(other, "the number added to a quaternion")
            return Quaternion._make(w, self.x, self.y, self.z)
        return NotImplemented

    def __radd__(self, other: object) -> Quaternion:
        return self.__add__(other)

    def __neg__(self) -> Quaternion:
        return Quaternion._make(-self.w, -self.x, -self.y, -self.z)

    def __pos__(self) -> Quaternion:
        return self

    def __sub__(self, other: object) -> Quaternion:
        if isinstance(other, Quaternion) or _is_real(other):
            return self + (-other)
        return NotImplemented

    def __rsub__(self, other: object) -> Quaternion:
        if _is_real(other):
            return (-self) + other
        return NotImplemented

    def __mul__(self, other: object) -> Quaternion:
        """The Hamilton product, written out from i*i = j*j = k*k = -1 and i*j = k."""
        if isinstance(other, Quaternion):
            a, b, c, d = self.w, self.x, self.y, self.z
            e, f, g, h = other.w, other.x, other.y, other.z
            return Quaternion._make(
                a * e - b * f - c * g - d * h,
                a * f + b * e + c * h - d * g,
                a * g - b * h + c * e + d * f,
                a * h + b * g - c * f + d * e,
            )
        if _is_real(other):
            s = _as_real(other, "the number multiplying a quaternion")
            return Quaternion._make(self.w * s, self.x * s, self.y * s, self.z * s)
        return NotImplemented

    def __rmul__(self, other: object) -> Quaternion:
        # Only a real number can land here, and real numbers commute with quaternions.
        if _is_real(other):
            return self.__mul__(other)
        return NotImplemented

    def __truediv__(self, other: object) -> Quaternion:
        if isinstance(other, Quaternion):
            raise TypeError(
                "dividing by a quaternion is ambiguous (p * q.inverse() and q.inverse() * p "
                "differ); write the product you mean with q.inverse()"
            )
        if not _is_real(other):
            return NotImplemented
        s = _as_real(other, "the divisor")
        if s == 0:
            raise ZeroDivisionError("cannot divide a quaternion by zero")
        return Quaternion._make(
            _divide(self.w, s), _divide(self.x, s), _divide(self.y, s), _divide(self.z, s)
        )

    def __pow__(self, t: object) -> Quaternion:
        """``q ** t``: for a unit quaternion, the same axis and ``t`` times the angle.

        An integer ``t`` is the product ``q * q * ... * q`` (of the inverse when
        ``t < 0``), exact for exact components and defined for any ``q``: ``i ** 2 == -1``.
        It is computed by repeated squaring (``q¹⁰ = (q⁴ q)²`` and so on), so
        ``q ** 1_000_000`` takes about 30 products, not a million. For a unit quaternion of
        floats each square is renormalised, so that ``q ** 2**40`` is still a unit
        quaternion, a rotation.

        Any other ``t`` needs a unit quaternion ``q = cos(θ/2) + sin(θ/2) a`` with
        ``θ = 2·atan2(|v|, w)`` in [0°, 360°]: then ``q ** t`` turns by ``t θ`` about ``a``.
        This is the principal power, and it is "t of the way to q" along the *short* way
        only when ``w >= 0``. For ``w < 0``, θ is over 180° and ``q ** t`` goes the long way
        round; ``-q`` is the same orientation with ``w > 0``, so for an animation use
        ``(-q) ** t`` (:func:`quatlesson.animation.power_frames` does).

        Raises
        ------
        ValueError
            For a non-integer ``t`` when ``q`` is not a unit quaternion, and when ``q`` is
            ``-1``: -1 is a full turn (360°) about *every* axis, so a fraction of it has no
            single answer. As an orientation -1 is no turn at all, the same as 1, and
            ``1 ** t`` is 1. Also for an infinite or NaN ``t``.
        TypeError
            For ``t`` given as text, such as ``q ** '0.5'``.

        Examples
        --------
        >>> from quatlesson import i
        >>> i ** 2 == -1
        True
        >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
        >>> axis, angle = (q ** 0.5).to_axis_angle(degrees=True)
        >>> round(angle, 6)
        45.0
        >>> axis, angle = ((-q) ** 0.5).to_axis_angle(degrees=True)  # half of 270°
        >>> round(angle, 6)
        135.0
        >>> round((q ** 2**40).norm(), 12)  # still a rotation
        1.0
        """
        if isinstance(t, str):
            raise _text_error("the exponent t of q ** t", t, "a number")
        if not _is_real(t):
            return NotImplemented
        if isinstance(t, (int, np.integer)):
            return self._integer_power(int(t))
        t = float(t)
        if not math.isfinite(t):
            raise ValueError(
                f"q ** t needs a finite exponent t, got t = {t!r}: q ** t turns t times as "
                "far as q, and an infinite (or NaN) number of turns ends at no orientation. "
                "Give an ordinary number, such as 0.5 or 3."
            )
        self._require_unit("q ** t")
        return self._power(t)

    def _integer_power(self, n: int) -> Quaternion:
        """``q * q * ... * q`` (n factors) by repeated squaring, exact for exact components.

        Reading n in binary, q^n is the product of the squares q, q², q⁴, q⁸, ... for the
        binary digits that are 1: about 2 log₂(n) products instead of n. For a unit
        quaternion of floats each square is divided by its norm: squaring doubles the
        round-off in ``|q|``, so 40 squarings (``q ** 2**40``) would move ``|q|`` about
        1e-4 away from 1, too far for ``rotate``.
        """
        if n < 0:
            return self.inverse()._integer_power(-n)
        exact = all(isinstance(c, Rational) for c in self)
        keep_unit = not exact and abs(self.norm() - 1) <= UNIT_TOLERANCE
        result = Quaternion._make(1, 0, 0, 0)
        square = self  # q to the power 2^k, for the binary digit k being read
        while n > 0:
            if n % 2 == 1:
                result = result * square  # powers of one q commute: the order is free
            n //= 2
            if n > 0:
                square = square * square
                if keep_unit:
                    square = square.normalized()
        return result

    def _power(self, t: float) -> Quaternion:
        """``cos(t θ/2) + sin(t θ/2) (axis)`` for ``q = cos(θ/2) + sin(θ/2) (axis)``.

        No norm check: callers check first. The identity 1 has no axis and needs none.
        -1 has no axis either, but its fractional powers would need one: refused.
        """
        length = math.hypot(self.x, self.y, self.z)
        half_angle = math.atan2(length, self.w)
        if length == 0:
            if self.w > 0:
                return Quaternion._make(1.0, 0.0, 0.0, 0.0)
            if float(t).is_integer():
                return Quaternion._make(1.0 if t % 2 == 0 else -1.0, 0.0, 0.0, 0.0)
            raise ValueError(
                f"(-1) ** {t:g} has no single answer: -1 is a full turn of 360 degrees about "
                "every axis, so a fraction of it could turn about any axis. As an "
                "orientation -1 is no turn at all, the same as 1: use 1 (or -q instead of "
                "q, so that w >= 0) for an animation."
            )
        axis = (self.x / length, self.y / length, self.z / length)
        new_half = t * half_angle
        s = math.sin(new_half)
        return Quaternion._make(
            math.cos(new_half), float(s * axis[0]), float(s * axis[1]), float(s * axis[2])
        )

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Quaternion):
            return (self.w, self.x, self.y, self.z) == (other.w, other.x, other.y, other.z)
        if _is_real(other):
            return self == Quaternion(other)
        return NotImplemented

    def __hash__(self) -> int:
        # Equal things must hash alike, and Quaternion(2) == 2: so a real one hashes as w.
        if self.x == 0 and self.y == 0 and self.z == 0:
            return hash(self.w)
        return hash((self.w, self.x, self.y, self.z))

    def conjugate(self) -> Quaternion:
        """``q* = w - xi - yj - zk``: the vector part negated.

        Examples
        --------
        >>> print(Quaternion(1, 2, 3, 4).conjugate())
        1 - 2i - 3j - 4k
        """
        return Quaternion._make(self.w, -self.x, -self.y, -self.z)

    def norm_squared(self) -> Real:
        """``|q|² = w² + x² + y² + z²``, exact for exact components (it equals ``q q*``)."""
        return self.w * self.w + self.x * self.x + self.y * self.y + self.z * self.z

    def norm(self) -> float:
        """``|q| = sqrt(w² + x² + y² + z²)``, without overflow or underflow.

        Squaring 1e200 gives 1e400, which overflows to infinity, and squaring 1e-200
        underflows to 0. ``math.hypot`` divides by the largest component before squaring
        and multiplies back after the square root, so neither happens.

        Examples
        --------
        >>> Quaternion(0, 3, 4, 0).norm()
        5.0
        >>> f"{Quaternion(1e200, 1e200, 0, 0).norm():.4g}"  # not inf
        '1.414e+200'
        """
        return math.hypot(self.w, self.x, self.y, self.z)

    def __abs__(self) -> float:
        return self.norm()

    def normalized(self) -> Quaternion:
        """A new quaternion ``q / |q|`` of norm 1 (``q`` itself is unchanged).

        Any non-zero ``q`` can be normalized, however large or small its components.

        Raises
        ------
        ValueError
            For the zero quaternion, which has no direction.

        Examples
        --------
        >>> print(Quaternion(0.707, 0, 0.707, 0).normalized())
        0.707107 + 0.707107j
        >>> print(Quaternion(1e-200, 0, 1e-200, 0).normalized())
        0.707107 + 0.707107j
        """
        if self.is_zero():
            raise ValueError("the zero quaternion has no direction: it cannot be normalized")
        return Quaternion._make(*_unit_vector(self))

    def inverse(self) -> Quaternion:
        """``q⁻¹ = q* / |q|²``, so that ``q * q.inverse() == 1``.

        Examples
        --------
        >>> print(Quaternion(1, 2, 3, 4).inverse())
        1/30 - (1/15)i - (1/10)j - (2/15)k
        """
        if self.is_zero():
            raise ValueError("the zero quaternion 0 + 0i + 0j + 0k has no inverse")
        n2 = self.norm_squared()
        if isinstance(n2, float) and not sys.float_info.min <= n2 <= sys.float_info.max:
            # |q|² underflowed or overflowed (components like 1e-200 or 1e200), although
            # q⁻¹ itself may be an ordinary number: divide by |q| twice instead.
            n = self.norm()
            return (self.conjugate() / n) / n
        return self.conjugate() / n2

    # ----- printing ---------------------------------------------------------------------

    def _terms(self) -> list[tuple[str, str]]:
        """Pairs (sign, text) of the non-zero terms, e.g. [('+', '1'), ('-', '2i')]."""
        scale = max(abs(float(c)) for c in self) or 1.0
        terms = []
        for value, unit in zip(self, ("", "i", "j", "k")):
            if isinstance(value, float) and abs(value) < 1e-12 * scale:
                value = 0.0  # round-off noise such as 1e-17 is shown as 0
            if value == 0:
                continue
            sign = "-" if value < 0 else "+"
            number = _format_number(abs(value))
            if unit and number == "1":
                number = ""
            elif unit and "/" in number:
                number = f"({number})"  # (1/15)i, so that it does not read as 1/(15i)
            terms.append((sign, number + unit))
        return terms

    def __str__(self) -> str:
        terms = self._terms()
        if not terms:
            return "0"
        first_sign, first = terms[0]
        text = ("-" if first_sign == "-" else "") + first
        for sign, term in terms[1:]:
            text += f" {sign} {term}"
        return text

    def __repr__(self) -> str:
        return f"Quaternion({self.w!r}, {self.x!r}, {self.y!r}, {self.z!r})"

    def _repr_pretty_(self, printer, cycle: bool) -> None:
        """In a notebook, show ``1 + 2i + 3j + 4k`` rather than the constructor call."""
        printer.text(str(self))

    def _repr_latex_(self) -> str:
        text = str(self)
        for fraction in sorted(
            {str(abs(c)) for c in self if isinstance(c, Fraction)}, key=len, reverse=True
        ):
            numerator, denominator = fraction.split("/")
            text = text.replace(f"({fraction})", rf"\tfrac{{{numerator}}}{{{denominator}}}")
            text = text.replace(fraction, rf"\tfrac{{{numerator}}}{{{denominator}}}")
        return f"${text}$"

    # ----- rotations --------------------------------------------------------------------

    @classmethod
    def from_axis_angle(
        cls, axis: Sequence[Real], angle: Real, degrees: bool = False
    ) -> Quaternion:
        """The unit quaternion of a rotation by ``angle`` about ``axis``.

        ``q = cos(θ/2) + sin(θ/2) (a_x i + a_y j + a_z k)`` with the axis normalised for you.

        Parameters
        ----------
        axis : three real numbers
            The direction to turn about (right-hand rule); any non-zero length.
        angle : real number
            The angle θ, in radians unless ``degrees=True``.
        degrees : bool
            Read ``angle`` in degrees.

        Examples
        --------
        >>> q = Quaternion.from_axis_angle((0, 0, 2), 90, degrees=True)
        >>> print(q)
        0.707107 + 0.707107k
        """
        a = _unit_axis(axis)
        theta = _number(angle, "angle", ANGLE_WANTED)
        if degrees:
            theta = math.radians(theta)
        half = theta / 2
        s = math.sin(half)
        return cls._make(math.cos(half), s * a[0], s * a[1], s * a[2])

    def to_axis_angle(self, degrees: bool = False) -> tuple[np.ndarray, float]:
        """The axis (a unit vector) and angle in [0, π] of the rotation ``q`` stands for.

        ``q`` and ``-q`` give the same answer, since they are the same rotation. The
        identity has no axis of its own: it returns the x axis with angle 0. The norm of
        ``q`` does not matter (``θ = 2 atan2(|v|, w)`` ignores scale), but zero is refused.

        Examples
        --------
        >>> axis, angle = Quaternion(0.707, 0, 0.707, 0).to_axis_angle(degrees=True)
        >>> axis, round(angle, 6)
        (array([0., 1., 0.]), 90.0)
        """
        if self.is_zero():
            raise ValueError("the zero quaternion is not a rotation: it has no axis or angle")
        self._require_finite("to_axis_angle")
        q = -self if self.w < 0 else self
        v = q.vector
        length = math.hypot(*v)  # hypot: no underflow for tiny vector parts
        angle = 2 * math.atan2(length, float(q.w))
        if length == 0:
            return np.array([1.0, 0.0, 0.0]), 0.0
        axis = v / length
        if q.w == 0:
            # At exactly 180 degrees, q and -q have opposite axes: pick one by a fixed rule.
            first = axis[np.nonzero(axis)[0][0]]
            if first < 0:
                axis = -axis
        axis = axis + 0.0  # turn -0.0 into 0.0 so it prints cleanly
        return axis, math.degrees(angle) if degrees else angle

    def _require_finite(self, action: str) -> None:
        """Refuse a quaternion whose components overflowed to infinity (or became NaN)."""
        if not all(math.isfinite(c) for c in self if isinstance(c, float)):
            raise ValueError(
                f"{action} needs finite components, but q = {self!r}: a product of very "
                "large numbers overflowed. Normalise the factors before multiplying."
            )

    def _require_unit(self, action: str) -> None:
        self._require_finite(action)
        n = self.norm()
        if abs(n - 1) > UNIT_TOLERANCE:
            squared = n * n
            # For |q| = 1e-200, |q|² underflows to 0: write it as a square rather than 0.
            squared_text = _format_norm(squared) if 0 < squared < math.inf else f"{n:.6g}²"
            raise ValueError(
                f"{action} needs a unit quaternion, but |q| = {_format_norm(n)}. A non-unit "
                f"q would also scale every point by |q|² = {squared_text}. Call "
                f"q.normalized() first (the tolerance is |q| within {UNIT_TOLERANCE:g} of 1)."
            )

    def to_matrix(self) -> np.ndarray:
        """The 3x3 rotation matrix ``M`` with ``M @ p`` equal to ``q p q*``.

        Examples
        --------
        >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
        >>> q.to_matrix().round(6) + 0.0
        array([[ 0., -1.,  0.],
               [ 1.,  0.,  0.],
               [ 0.,  0.,  1.]])
        """
        self._require_unit("to_matrix")
        w, x, y, z = (float(c) for c in self)
        return np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
            ]
        )

    @classmethod
    def from_matrix(cls, matrix: object) -> Quaternion:
        """The unit quaternion (with ``w >= 0``) of a 3x3 rotation matrix.

        Uses Shepperd's method: it divides by the largest of ``|w|, |x|, |y|, |z|``, so it
        stays accurate near 180 degrees, where ``w`` is close to zero.

        A matrix that is a rotation only up to rounding (``M.T @ M`` within
        ``MATRIX_TOLERANCE`` of ``I``, as for a matrix printed to 4 decimals) is accepted,
        and the four numbers read off it are divided by their length, so the answer is a
        unit quaternion, as accurate as the matrix's digits. A matrix further off is
        refused: snap it to the nearest rotation first with
        ``quatlesson.alternatives.snap_to_rotation``.

        Examples
        --------
        >>> M = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
        >>> print(Quaternion.from_matrix(M))
        0.707107 + 0.707107k
        >>> printed = [[0.5, -0.8660, 0], [0.8660, 0.5, 0], [0, 0, 1]]  # 60° about z
        >>> print(Quaternion.from_matrix(printed))  # cos 30° + sin 30° k, to 4 digits
        0.866032 + 0.499989k
        """
        M = _rotation_matrix(matrix)
        trace = M[0, 0] + M[1, 1] + M[2, 2]
        # Four times the square of each component; the largest is the safe one to divide by.
        squares = [
            1 + trace,
            1 + 2 * M[0, 0] - trace,
            1 + 2 * M[1, 1] - trace,
            1 + 2 * M[2, 2] - trace,
        ]
        largest = int(np.argmax(squares))
        s = 2 * math.sqrt(squares[largest])  # s = 4 * (largest component)
        if largest == 0:
            q = (s / 4, (M[2, 1] - M[1, 2]) / s, (M[0, 2] - M[2, 0]) / s, (M[1, 0] - M[0, 1]) / s)
        elif largest == 1:
            q = ((M[2, 1] - M[1, 2]) / s, s / 4, (M[0, 1] + M[1, 0]) / s, (M[0, 2] + M[2, 0]) / s)
        elif largest == 2:
            q = ((M[0, 2] - M[2, 0]) / s, (M[0, 1] + M[1, 0]) / s, s / 4, (M[1, 2] + M[2, 1]) / s)
        else:
            q = ((M[1, 0] - M[0, 1]) / s, (M[0, 2] + M[2, 0]) / s, (M[1, 2] + M[2, 1]) / s, s / 4)
        result = cls(*(float(c) for c in q)).normalized()
        return -result if result.w < 0 else result

    def rotate(self, points: object) -> np.ndarray:
        """Rotate one point, shape (3,), or many, shape (N, 3): ``p' = q p q*``.

        Multiplying ``q p q*`` out gives, for each point, the same linear combination of
        its coordinates: the matrix ``M = q.to_matrix()``. So many points are rotated with
        one matrix product ``M @ p`` with the points as columns, which is as fast as numpy
        allows (the result is that product transposed back, one row per point).

        Raises
        ------
        ValueError
            If ``q`` is not a unit quaternion (``|q|`` more than ``UNIT_TOLERANCE`` from 1),
            or the points do not have shape (3,) or (N, 3).

        Examples
        --------
        >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
        >>> q.rotate((1, 0, 2)).round(6) + 0.0
        array([0., 1., 2.])
        """
        self._require_unit("rotate (q p q*)")
        p = _points_array(points)
        # (M @ p.T).T rather than p @ M.T: the same numbers, but BLAS runs this layout
        # about twice as fast on 10**6 points.
        return (self.to_matrix() @ p.T).T

    def spoken(self) -> str:
        """``q`` in words a screen reader reads sensibly, e.g. ``0.707 plus 0.707 j``.

        The numbers are those ``str(q)`` prints; "+" and "-" become "plus" and "minus",
        ``i``, ``j``, ``k`` stand apart and a fraction is read "1 over 2".

        Examples
        --------
        >>> Quaternion(0.707, 0, 0.707, 0).spoken()
        '0.707 plus 0.707 j'
        >>> Quaternion(Fraction(1, 2), -2, 0, -1).spoken()
        '1 over 2 minus 2 i minus k'
        """
        words = []
        for sign, term in self._terms() or [("+", "0")]:
            unit = term[-1] if term[-1] in "ijk" else ""
            number = term[: len(term) - len(unit)].strip("()").replace("/", " over ")
            said = " ".join(part for part in (number, unit) if part)
            joiner = "minus " if sign == "-" else ("plus " if words else "")
            words.append(joiner + said)
        return " ".join(words)


def _format_norm(value: float) -> str:
    """6 significant digits, or more when 6 would round a norm just outside 1 to "1"."""
    text = f"{value:.6g}"
    return f"{value:.10g}" if text == "1" else text


def _is_real(value: object) -> bool:
    return isinstance(value, (Real, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )


def _vector3(values: object, name: str) -> tuple[float, float, float]:
    """Three finite real numbers, or a clear error saying what was expected."""
    if isinstance(values, Quaternion):
        raise TypeError(f"{name} must be 3 numbers (x, y, z), not a Quaternion; use q.vector")
    x, y, z = _finite_numbers(values, f"{name} must be", "(x, y, z)")
    return x, y, z


def _finite_numbers(values: object, subject: str, layout: str) -> list[float]:
    """As many finite real numbers as ``layout`` names (``"(x, y, z)"``: three), or an
    error that begins with ``subject`` (``"point must be"``) and says what was wrong."""
    count = layout.count(",") + 1
    # The common cases (plain numbers, or a numpy vector of them) without a new array:
    # checkers and sliders make quaternions by the thousand, and that array costs more
    # than the rotation itself.
    plain = values
    if isinstance(values, np.ndarray) and values.shape == (count,) and values.dtype.kind in "fiu":
        plain = values.tolist()
    if isinstance(plain, (tuple, list)) and len(plain) == count:
        if all(type(c) is float or type(c) is int for c in plain):
            numbers = [float(c) for c in plain]
            if all(math.isfinite(c) for c in numbers):
                return numbers
    wanted = f"{subject} {count} numbers {layout}"
    if _contains_text(values):
        raise TypeError(f"{wanted}, got text: {values!r}. Write the numbers without quotes.")
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{wanted}, got {values!r}") from None
    if array.shape != (count,):
        raise ValueError(f"{wanted}, got an array of shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(
            f"{subject} finite numbers, got {values!r}: replace the NaN or infinity with "
            "an ordinary number"
        )
    return [float(c) for c in array]


def _unit_vector(values: Sequence[Real]) -> list[float]:
    """``values / |values|`` for non-zero numbers, however large or small they are."""
    components = [float(c) for c in values]
    # First scale by the power of two nearest the largest component. That is exact (only
    # the exponents change) and brings every component into [-1, 1], so that even
    # components as small as 1e-320, whose norm hypot cannot resolve, come out right.
    exponent = math.frexp(max(abs(c) for c in components))[1]
    scaled = [math.ldexp(c, -exponent) for c in components]
    length = math.hypot(*scaled)
    return [c / length for c in scaled]


def _unit_axis(axis: object) -> tuple[float, float, float]:
    x, y, z = _vector3(axis, "axis")
    if x == 0 and y == 0 and z == 0:
        raise ValueError("the axis (0, 0, 0) has no direction: give a non-zero axis")
    x, y, z = _unit_vector((x, y, z))
    return x, y, z


def _points_array(points: object) -> np.ndarray:
    if isinstance(points, Quaternion):
        raise TypeError(
            "rotate takes coordinates, not a Quaternion: pass p.vector, or compute "
            "q * p * q.conjugate() with quaternions"
        )
    p = _number_array(points, "points", "numbers: one point (x, y, z) or an (N, 3) array")
    if p.ndim == 0 or p.shape[-1] != 3 or p.ndim > 2:
        raise ValueError(
            f"points must have shape (3,) for one point or (N, 3) for N points, got shape {p.shape}"
        )
    return p


def as_matrix3(matrix: object, name: str = "the matrix") -> np.ndarray:
    """``matrix`` as a 3x3 float array (a copy), or a clear error saying what was expected.

    Examples
    --------
    >>> as_matrix3([[1, 0, 0], [0, 1, 0], [0, 0, 1]]).shape
    (3, 3)
    """
    M = np.array(_number_array(matrix, name, "3x3 numbers"))  # a copy: callers may change it
    if M.shape != (3, 3):
        raise ValueError(f"{name} must be 3x3, of shape (3, 3), got shape {M.shape}")
    return M


def _rotation_matrix(matrix: object) -> np.ndarray:
    """``matrix`` as a float array, if it is a rotation up to ``MATRIX_TOLERANCE``."""
    M = as_matrix3(matrix, "a rotation matrix")
    error = float(np.abs(M.T @ M - np.eye(3)).max())
    determinant = float(np.linalg.det(M))
    found = (
        "not a rotation matrix: a rotation has M.T @ M = I and det M = +1, but here "
        f"M.T @ M differs from I by up to {error:.3g} and det M = {determinant:.6g}"
    )
    if determinant <= 0:
        raise ValueError(f"{found}: a mirror (det M < 0) or a flattening is no rotation")
    if error > MATRIX_TOLERANCE:
        raise ValueError(
            f"{found} (the tolerance is {MATRIX_TOLERANCE:g}). If M is a rotation that "
            "drifted or was rounded, snap it to the nearest rotation first:\n"
            "    from quatlesson.alternatives import snap_to_rotation\n"
            "    Quaternion.from_matrix(snap_to_rotation(M))"
        )
    return M


def isclose(p: Quaternion, q: Quaternion, tol: float = 1e-9) -> bool:
    """True when every component of ``p`` and ``q`` differs by at most ``tol``.

    This compares quaternions, not rotations: ``q`` and ``-q`` are not close, although
    they rotate the same way (see :func:`same_rotation`).

    Examples
    --------
    >>> from quatlesson import Quaternion, isclose
    >>> isclose(Quaternion(0.1 + 0.2, 0, 0, 0), Quaternion(0.3, 0, 0, 0))
    True
    """
    if not isinstance(p, Quaternion) or not isinstance(q, Quaternion):
        raise TypeError(
            f"isclose compares two Quaternions, got {type(p).__name__} and {type(q).__name__}"
        )
    tol = _number(tol, "tol", "a number >= 0, the largest difference allowed")
    return all(abs(a - b) <= tol for a, b in zip(p, q))


def same_rotation(p: Quaternion, q: Quaternion, tol: float = 1e-9) -> bool:
    """True when ``p`` and ``q`` are the same rotation: ``p`` close to ``q`` or to ``-q``.

    Examples
    --------
    >>> from quatlesson import Quaternion, same_rotation
    >>> q = Quaternion.from_axis_angle((1, 0, 0), 1.0)
    >>> same_rotation(q, -q)
    True
    """
    return isclose(p, q, tol) or isclose(p, -q, tol)


def slerp(q0: Quaternion, q1: Quaternion, t: Real) -> Quaternion:
    """Spherical linear interpolation from ``q0`` (t = 0) to ``q1`` (t = 1).

    It turns at constant angular speed along the shortest path: when ``q0 · q1 < 0`` it
    heads for ``-q1``, the same orientation as ``q1`` but the shorter way round. It is
    ``q0 (q0⁻¹ q1)^t``, with the sign of ``q1`` chosen first.

    Three consequences of the shortest-path rule:

    * Orientations 180° apart (``q0 · q1 = 0``) have *two* shortest paths, one each way
      round. Which one slerp takes follows the sign of ``q0 · q1``, so round-off noise
      in the keys can flip the animation from one way to the other.
    * slerp never turns by more than 180°: a deliberate spin of 270°, or of several full
      turns, cannot be given as two keys. Step the angle instead (``from_axis_angle``
      with a growing angle), or put keys less than 180° apart.
    * In a chain of keyframes, choose the sign of each key against the previous key
      (as chosen), not against the first: :func:`quatlesson.animation.align_signs`.

    Examples
    --------
    >>> from quatlesson import Quaternion, slerp
    >>> q0 = Quaternion(1.0, 0.0, 0.0, 0.0)
    >>> q1 = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> axis, angle = slerp(q0, q1, 0.5).to_axis_angle(degrees=True)
    >>> round(angle, 6)
    45.0
    """
    for name, q in (("q0", q0), ("q1", q1)):
        if not isinstance(q, Quaternion):
            raise TypeError(f"slerp needs Quaternions, but {name} is {type(q).__name__}")
        q._require_unit(f"slerp ({name})")
    t = _number(t, "t", T_WANTED)
    dot = q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z
    if dot < 0:
        q1 = -q1
    # The power without a second norm check: q0 and q1 each passed, but their product
    # may be up to twice the tolerance from 1. It also handles q0 == q1 (no 0/0).
    return q0 * (q0.conjugate() * q1)._power(t)


#: The three units, so that ``1 + 2*i + 3*j + 4*k`` is a quaternion.
i = Quaternion(0, 1, 0, 0)
j = Quaternion(0, 0, 1, 0)
k = Quaternion(0, 0, 0, 1)
