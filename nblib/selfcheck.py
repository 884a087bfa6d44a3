"""Self-checks for the exercises: one verdict, *right* or *not yet*, never the answer.

Every exercise ends in a check cell that calls :func:`check` with the
exercise's **predicate**: a function that returns ``True`` when the answer
meets the criterion and otherwise returns ``False`` or a short reason, or
raises :class:`NotYet` (``expect``/``exact`` do that for you).  The same
predicate decides for the student and for the grader:

* in a student's notebook ``check`` prints one line, ``Exercise 2: right`` or
  ``Exercise 2: not yet (reason)``, and returns ``None``; the notebook runs on
  to the end whatever the answer;
* when nbgrader runs the notebook (``nbgrader validate`` and ``autograde``
  set the environment variable ``NBGRADER_EXECUTION``) ``check`` prints the
  same line and then raises :class:`NotYet` for an answer that is not yet
  right, so the Validate button fails and the autograder gives no points.

A number the student *predicts* is compared through its :func:`fingerprint`,
so the check cell neither prints nor contains the value.

Examples
--------
>>> from fractions import Fraction
>>> from nblib.selfcheck import check, exact, expect, fingerprint
>>> answer = Fraction(3, 4)
>>> check("Exercise 1", lambda: exact(answer) == Fraction(3, 4))
Exercise 1: right
>>> answer = 0.75                       # the prompt asked for a Fraction
>>> check("Exercise 1", lambda: exact(answer) == Fraction(3, 4))
Exercise 1: not yet (expected a Fraction, got float)
>>> del answer                          # as in a student copy before the answer cell runs
>>> check("Exercise 1", lambda: exact(answer) == Fraction(3, 4))
Exercise 1: not yet (no answer yet: name 'answer' is not defined; run your answer cell first)
>>> fingerprint(0.75) == fingerprint(3 / 4) == fingerprint(0.7500000000001)
True
>>> fingerprint(Fraction(1, 3), digits=None) == fingerprint(Fraction(333333333, 10**9), digits=None)
False
"""

from __future__ import annotations

import hashlib
import math
import os
from collections.abc import Callable
from fractions import Fraction
from numbers import Integral, Number, Rational
from typing import Any

__all__ = ["NotYet", "check", "exact", "expect", "fingerprint", "grading"]


class NotYet(AssertionError):
    """An answer that does not (yet) meet an exercise's criterion; its message is one readable line."""


def grading() -> bool:
    """True when nbgrader runs the notebook (``nbgrader validate`` or ``autograde``).

    nbgrader 0.9 sets ``NBGRADER_EXECUTION`` to ``"validate"`` or
    ``"autograde"`` while it executes a notebook.
    """
    return bool(os.environ.get("NBGRADER_EXECUTION"))


def expect(condition: object, reason: str) -> None:
    """Raise :class:`NotYet` with ``reason`` unless ``condition`` is exactly true.

    ``condition`` must be ``True`` (or a numpy boolean scalar that is true);
    a list, an array with several entries or any other object counts as
    not met, so a predicate cannot pass by accident.

    >>> expect(1 + 1 == 2, "arithmetic")
    >>> expect([False], "a list is not a truth value")
    Traceback (most recent call last):
    ...
    nblib.selfcheck.NotYet: a list is not a truth value
    """
    if not _is_true(condition):
        raise NotYet(reason)


def _type_name(value: object) -> str:
    return type(value).__name__


def exact(value: Any, name: str | None = None) -> Fraction | list[Any]:
    """``value`` as a ``Fraction`` if it is an exact rational, else :class:`NotYet`.

    Accepted: ``int``, ``Fraction`` and sympy's ``Integer``/``Rational``.
    Refused (with ``"expected a Fraction, got float"`` or the like): floats
    of any kind, ``bool``, strings, symbolic expressions.  With a list, tuple
    or 1-d array of values, a list of Fractions of the same length.

    >>> exact(3), exact(Fraction(2, 6))
    (Fraction(3, 1), Fraction(1, 3))
    >>> exact([1, Fraction(1, 2)])
    [Fraction(1, 1), Fraction(1, 2)]
    >>> exact(0.5, "answer_1")
    Traceback (most recent call last):
    ...
    nblib.selfcheck.NotYet: answer_1: expected a Fraction, got float
    """
    where = f"{name}: " if name else ""
    if isinstance(value, (list, tuple)):
        return [
            exact(v, f"{name}[{k}]" if name else f"entry {k}")
            for k, v in enumerate(value)
        ]
    if (
        hasattr(value, "ndim")
        and hasattr(value, "tolist")
        and getattr(value, "ndim", 0) >= 1
    ):
        return exact(value.tolist(), name)
    if value is None or value is Ellipsis:
        raise NotYet(f"{where}no answer yet")
    if isinstance(value, bool):
        raise NotYet(f"{where}expected a Fraction, got bool")
    if isinstance(value, Fraction):
        return value
    if isinstance(value, Integral):
        return Fraction(int(value))
    if getattr(value, "is_Rational", False) is True:  # sympy Integer / Rational
        return Fraction(int(value.p), int(value.q))
    if isinstance(value, Rational) and not isinstance(value, float):
        return Fraction(int(value.numerator), int(value.denominator))
    raise NotYet(f"{where}expected a Fraction, got {_type_name(value)}")


def _is_true(result: object) -> bool:
    """Only ``True`` itself, a numpy boolean scalar or a 0-d boolean array that is true count as true."""
    if result is True:
        return True
    kind = getattr(getattr(result, "dtype", None), "kind", None)
    if kind == "b" and getattr(result, "shape", None) == ():
        try:
            return bool(result) is True
        except Exception:
            return False
    return False


def _unanswered(exc: BaseException) -> str | None:
    """A reason when an exception means 'the placeholder is still there', else None."""
    if isinstance(exc, NameError):
        return f"no answer yet: {exc}; run your answer cell first"
    if isinstance(exc, NotImplementedError):
        return "no answer yet"
    return None


def _reason(exc: BaseException) -> str:
    if isinstance(exc, NotYet):
        return str(exc)
    reason = _unanswered(exc)
    if reason is not None:
        return reason
    text = " ".join(str(exc).split())
    if len(text) > 200:
        text = text[:197] + "..."
    reason = f"{type(exc).__name__}: {text}" if text else type(exc).__name__
    if "NoneType" in text:
        reason += " -- does your function return its result?"
    return reason


def check(
    label: str, test: Callable[..., Any] | Any, *args: Any, **kwargs: Any
) -> None:
    """Run the predicate ``test(*args, **kwargs)`` and print ``"<label>: right"`` or ``"<label>: not yet (...)"``.

    Parameters
    ----------
    label : str
        What is checked, e.g. ``"Exercise 2"``.
    test : callable
        The exercise's predicate.  It returns ``True`` for a right answer;
        ``False``, a string (the reason) or anything else means not yet, as
        does raising (``NotYet``, ``AssertionError``, a ``NameError`` from an
        answer cell not run yet, any error of the student's code, even
        ``SystemExit``).  A non-callable ``test`` is taken as the result.

    Returns
    -------
    None
        Nothing (a check cell shows its printed line only).

    Raises
    ------
    NotYet
        Only under nbgrader (see :func:`grading`) and only when the answer
        is not yet right, so that validation fails and the autograder gives
        no points; in a student's notebook ``check`` never raises.
    """
    try:
        result = test(*args, **kwargs) if callable(test) else test
        if _is_true(result):
            reason = None
        elif isinstance(result, str) and result.strip():
            reason = result.strip()
        elif result is False or _is_false_scalar(result):
            reason = ""
        elif result is None or result is Ellipsis:
            reason = "no answer yet"
        else:
            reason = (
                f"the check got a {_type_name(result)} where it expects True or False"
            )
    except (
        Exception,
        SystemExit,
    ) as exc:  # a self-check reports; it never stops the student's notebook
        reason = _reason(exc)
    if reason is None:
        print(f"{label}: right")
        return None
    line = f"{label}: not yet ({reason})" if reason else f"{label}: not yet"
    print(line)
    if grading():
        raise NotYet(line) from None
    return None


def _is_false_scalar(result: object) -> bool:
    kind = getattr(getattr(result, "dtype", None), "kind", None)
    return kind == "b" and getattr(result, "shape", None) == ()


def _canonical(value: Any, digits: int | None) -> str:
    if isinstance(value, str):
        return "s:" + value.strip().lower()
    if isinstance(value, bool) or value is None or value is Ellipsis:
        raise TypeError(
            f"cannot fingerprint {value!r}: give a number, a word or a list of them"
        )
    if isinstance(value, dict):
        items = sorted(
            (_canonical(k, digits), _canonical(v, digits)) for k, v in value.items()
        )
        return "{" + ",".join(f"{k}={v}" for k, v in items) + "}"
    if hasattr(value, "free_symbols") and not isinstance(
        value, Number
    ):  # a sympy expression
        if value.free_symbols:
            raise TypeError(
                f"cannot fingerprint the expression {value}: it still contains {sorted(map(str, value.free_symbols))}"
            )
        value = value.evalf(30) if not getattr(value, "is_Rational", False) else value
    if hasattr(value, "tolist") and not isinstance(value, (list, tuple)):
        value = (
            value.tolist()
        )  # numpy arrays (0-d ones give a scalar) and numpy scalars
        if isinstance(value, (bool, str)) or value is None:
            return _canonical(value, digits)
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(_canonical(v, digits) for v in value) + "]"
    if isinstance(value, complex):
        raise TypeError(f"cannot fingerprint the complex number {value!r}")
    if digits is None:  # exact mode: rationals only
        return "q:" + str(exact(value))
    if isinstance(value, Number) or getattr(value, "is_number", False):
        if isinstance(value, Integral) and not getattr(value, "is_Float", False):
            value = int(value)
            if (
                abs(value) >= 2**53
            ):  # beyond exact floats (and 10**400 beyond floats at all): exact digits
                return "i:" + str(value)
        try:
            x = float(value)
        except (OverflowError, TypeError) as exc:
            raise ValueError(f"cannot fingerprint {value!r}: {exc}") from None
        if not math.isfinite(x):
            raise ValueError(
                f"cannot fingerprint {x!r}: a fingerprint needs a finite number"
            )
        x = round(x, digits)
        return "n:" + repr(0.0 if x == 0 else x)
    raise TypeError(
        f"cannot fingerprint a {_type_name(value)}: give a number, a word, or a list, tuple, dict or array of them"
    )


def fingerprint(value: Any, digits: int | None = 9) -> str:
    """A short hash of ``value``, to compare a predicted answer without showing it.

    Parameters
    ----------
    value : number, str, list, tuple, dict or array
        Nested lists, tuples, dicts and numpy arrays of numbers and words.
        Strings compare case-insensitively after stripping.
    digits : int or None
        Numbers are rounded to ``digits`` decimals (``Fraction`` compares as
        its float; use it for answers with short decimal values, away from a
        rounding boundary).  ``digits=None`` compares exactly: every number
        must then be an exact rational (``int``, ``Fraction``, sympy
        ``Rational``), otherwise :class:`NotYet` says what it got.

    Returns
    -------
    str
        16 hexadecimal digits.

    Raises
    ------
    TypeError
        For booleans, ``None``, generators, complex numbers, sympy
        expressions with free symbols and other objects.
    ValueError
        For NaN, infinities and numbers too large for a float (integers of
        any size are fine).

    >>> fingerprint([0.125, 0.75, 0.125]) == fingerprint((1/8, 3/4, 1/8))
    True
    >>> fingerprint("Truth") == fingerprint("truth")
    True
    >>> fingerprint({"truth": 0.5, "falsity": 0.25}) == fingerprint({"falsity": 1/4, "truth": 1/2})
    True
    >>> fingerprint(10**400) == fingerprint(10**400 + 1)
    False
    """
    if digits is not None and (
        not isinstance(digits, Integral) or isinstance(digits, bool) or digits < 0
    ):
        raise ValueError(
            f"digits = {digits!r}; expected a non-negative integer or None (exact)"
        )
    return hashlib.sha256(_canonical(value, digits).encode()).hexdigest()[:16]
