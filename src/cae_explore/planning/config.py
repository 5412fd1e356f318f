"""Explorer parameters from a nested mapping (rosparam / YAML), checked key by key."""
from dataclasses import fields, is_dataclass, replace

from ..errors import ParameterError
from .explorer import ExplorerParams


def explorer_params_from_dict(values, base=None):
    """Build :class:`ExplorerParams` from ``{"method": ..., "clusters": {...}, ...}``.

    Unknown keys and out-of-range values raise :class:`ParameterError` naming the key.
    """
    values = dict(values or {})
    method = values.get("method", "cae")
    base = base or ExplorerParams(method=method)
    return _apply(base, values, "explorer")


def _apply(obj, values, where):
    if not isinstance(values, dict):
        raise ParameterError(f"{where}: expected a mapping, got {values!r}")
    known = {f.name: f for f in fields(obj)}
    changes = {}
    for key, value in values.items():
        if key not in known:
            raise ParameterError(f"{where}.{key}: unknown parameter; known: {sorted(known)}")
        current = getattr(obj, key)
        if is_dataclass(current):
            changes[key] = _apply(current, value, f"{where}.{key}")
        else:
            changes[key] = value
    try:
        return replace(obj, **changes)
    except (TypeError, ValueError) as exc:
        raise ParameterError(f"{where}: {exc}") from None
