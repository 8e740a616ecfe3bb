"""Validators of keyword options at the public entry points (as pytransform3d's ``check_*``).

The geometry's own arguments have theirs in :mod:`urr2rru.geometry` (``check_pose``,
``check_modes``, ``check_design``); these check the rest: numbers, counts, choices,
thread counts. Each returns the validated value and raises
:class:`urr2rru.errors.InvalidOptionError` naming the parameter, so that the functions
below an entry point can trust their arguments.
"""

from __future__ import annotations

import numbers

import numpy as np

from .errors import InvalidOptionError

__all__ = ["check_choice", "check_count", "check_real", "check_threads"]


def check_real(value, name, low=-np.inf, high=np.inf, low_open=False, high_open=False):
    """A finite real number (not a bool) in [low, high] (ends open if asked); returns float."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InvalidOptionError(f"{name} must be a number, got {value!r:.80}")
    value = float(value)
    below = value <= low if low_open else value < low
    above = value >= high if high_open else value > high
    if not np.isfinite(value) or below or above:
        left, right = "(" if low_open else "[", ")" if high_open else "]"
        raise InvalidOptionError(f"{name} must be a finite number in {left}{low:g}, {high:g}"
                                 f"{right}, got {value!r}")
    return value


def check_count(value, name, minimum=1):
    """An integer (not a bool) >= ``minimum``; returns int."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral,)):
        raise InvalidOptionError(f"{name} must be an integer >= {minimum}, got {value!r:.80}")
    if value < minimum:
        raise InvalidOptionError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def check_choice(value, name, choices):
    """One of ``choices`` (compared by equality, strings only where the choices are)."""
    if not isinstance(value, str) or value not in choices:
        raise InvalidOptionError(f"{name} must be one of {tuple(choices)}, got {value!r:.80}")
    return value


def check_threads(threads):
    """None (the default fan-out) or a thread count >= 1."""
    return None if threads is None else check_count(threads, "threads")
