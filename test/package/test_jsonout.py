"""Results are strict JSON: values that are not finite become null."""
import json
import math

import pytest

from cae_explore import jsonout


def strict_loads(text):
    return json.loads(text, parse_constant=lambda name: pytest.fail(f"not JSON: {name}"))


def test_not_finite_numbers_become_null_at_any_depth():
    value = {"a": math.nan, "b": [1.5, math.inf, (-math.inf, 2)], "c": {"d": math.nan},
             "e": "NaN", "f": 3, "g": None, "h": True}
    assert strict_loads(jsonout.dumps(value)) == {
        "a": None, "b": [1.5, None, [None, 2]], "c": {"d": None}, "e": "NaN", "f": 3,
        "g": None, "h": True}


def test_finite_values_are_written_as_json_writes_them():
    value = {"x": 0.1, "n": [1, 2.5e-9], "s": "ok"}
    assert jsonout.dumps(value, indent=2) == json.dumps(value, indent=2)
