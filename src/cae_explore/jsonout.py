"""JSON that every parser reads: a number that is not finite is written as ``null``.

Python's ``json`` writes NaN and Infinity, which are not JSON (jq, JavaScript and most
other readers refuse the whole file). Results hold such values where a measure does not
exist: a bag has no clearance or wall time, a model that never reached the goal has no
mean time. They become ``null``, meaning "not measured".
"""
import json
import math


def finite_or_none(value):
    """``value`` with every float that is not finite, at any depth of dicts, lists and
    tuples, replaced by None."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite_or_none(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_or_none(v) for v in value]
    return value


def dumps(value, **kwargs):
    """:func:`json.dumps` of :func:`finite_or_none` ``(value)`` (strict: never NaN)."""
    return json.dumps(finite_or_none(value), allow_nan=False, **kwargs)
