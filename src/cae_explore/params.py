"""Checked parameters: every value has a unit, a range and a clear error when out of it."""
import math
import numbers

from .errors import ParameterError


def check_number(name, value, low=-math.inf, high=math.inf, unit="", low_open=False,
                 high_open=False):
    """Return ``value`` as a float after checking it is a number inside [low, high].

    ``low_open`` / ``high_open`` make that end of the interval exclusive. NaN is always
    refused; infinity only where the range itself is unbounded on that side.
    Raises :class:`ParameterError` naming the parameter, its unit and its range.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(f"{name}: expected a number{_unit(unit)}, got {value!r}")
    value = float(value)
    if math.isnan(value):
        raise ParameterError(f"{name}: must be a number{_unit(unit)}, got NaN")
    too_low = value <= low if low_open else value < low
    too_high = value >= high if high_open else value > high
    if too_low or too_high:
        lo = ("(" if low_open else "[") + _fmt(low)
        hi = _fmt(high) + (")" if high_open else "]")
        raise ParameterError(f"{name}: {value:g}{_unit(unit)} is out of range {lo}, {hi}")
    return value


def check_int(name, value, low=-math.inf, high=math.inf):
    """Return ``value`` as an int after checking it is a whole number inside [low, high]."""
    whole = isinstance(value, numbers.Integral) or (
        isinstance(value, float) and value.is_integer())
    if isinstance(value, bool) or not whole:
        raise ParameterError(f"{name}: expected a whole number, got {value!r}")
    value = int(value)
    if value < low or value > high:
        raise ParameterError(f"{name}: {value} is out of range [{_fmt(low)}, {_fmt(high)}]")
    return value


def check_choice(name, value, choices):
    """Return ``value`` if it is one of ``choices``."""
    if value not in choices:
        raise ParameterError(f"{name}: {value!r} is not one of {sorted(choices)}")
    return value


def check_bool(name, value):
    """Return ``value`` after checking it is ``True`` or ``False`` (not 0, 1 or a string)."""
    if not isinstance(value, bool):
        raise ParameterError(f"{name}: expected true or false, got {value!r}")
    return value


def _unit(unit):
    return f" {unit}" if unit else ""


def _fmt(x):
    return "-inf" if x == -math.inf else "inf" if x == math.inf else f"{x:g}"
