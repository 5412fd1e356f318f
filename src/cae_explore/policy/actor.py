"""The trained actor in numpy: what the robot runs (no torch on the robot).

A model file is an ``.npz`` holding the layers ``w0, b0, w1, b1, ...`` (weights
``(out, in)``), and ``meta``: a JSON string with the observation parameters, the
observation layout and the hidden sizes. Loading checks all of it against each other.
"""
import json
import zipfile
from pathlib import Path

import numpy as np

from ..errors import CaeError
from .observation import ObservationParams, observation_layout


# Trained actors' weights are of order 1 (those shipped: below 10); one far larger means a
# diverged training run, whose outputs saturate or overflow. The bound is our choice.
MAX_WEIGHT = 1e4


class PolicyModelError(CaeError, ValueError):
    """A model file is missing, truncated or does not match what the code expects."""


class NumpyActor:
    """``obs (25,) or (45,) -> action (2,)`` in [-1, 1]: ReLU hidden layers, tanh head."""

    def __init__(self, layers, observation_params, meta=None):
        self.layers = [(np.asarray(w, np.float32), np.asarray(b, np.float32)) for w, b in layers]
        self.observation = observation_params
        self.meta = meta or {}
        if self.layers[0][0].shape[1] != observation_params.size:
            raise PolicyModelError(f"first layer takes {self.layers[0][0].shape[1]} inputs, the "
                                   f"observation has {observation_params.size}")
        if self.layers[-1][0].shape[0] != 2:
            raise PolicyModelError("the last layer must output 2 values (v, w)")

    def __call__(self, obs):
        x = np.asarray(obs, np.float32)
        for i, (w, b) in enumerate(self.layers):
            x = w @ x + b
            x = np.tanh(x) if i == len(self.layers) - 1 else np.maximum(x, 0.0)
        return x

    def save(self, path, extra_meta=None):
        meta = dict(self.meta, **(extra_meta or {}))
        meta.update(layout=observation_layout(self.observation),
                    observation=self.observation.__dict__,
                    sizes=[int(w.shape[1]) for w, _ in self.layers] + [2])
        arrays = {}
        for i, (w, b) in enumerate(self.layers):
            arrays[f"w{i}"], arrays[f"b{i}"] = w, b
        np.savez(path, meta=json.dumps(meta), **arrays)

    @classmethod
    def load(cls, path):
        """Load and check a model file; raises :class:`PolicyModelError` naming the file."""
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as data:
                meta = json.loads(str(data["meta"]))
                layers, i = [], 0
                while f"w{i}" in data:
                    layers.append((data[f"w{i}"], data[f"b{i}"]))
                    i += 1
        except FileNotFoundError:
            raise PolicyModelError(f"{path}: model file not found") from None
        except ValueError as exc:
            if "pickled" in str(exc):  # not an .npz of arrays: refuse, and never unpickle it
                raise PolicyModelError(f"{path}: not a cae_explore model (an .npz of layer "
                                       "arrays and meta)") from None
            raise PolicyModelError(f"{path}: not a readable model file ({exc})") from None
        except (OSError, KeyError, EOFError, zipfile.BadZipFile) as exc:
            raise PolicyModelError(f"{path}: not a readable model file ({exc})") from None
        if not layers:
            raise PolicyModelError(f"{path}: no layers")
        for k, (w, b) in enumerate(layers):
            if w.ndim != 2 or b.shape != (w.shape[0],):
                raise PolicyModelError(f"{path}: layer {k} has weights {w.shape}, bias {b.shape}")
            if k and w.shape[1] != layers[k - 1][0].shape[0]:
                raise PolicyModelError(f"{path}: layer {k} does not fit layer {k - 1}")
            if not (np.all(np.isfinite(w)) and np.all(np.isfinite(b))):
                raise PolicyModelError(f"{path}: layer {k} has NaN or infinite weights")
            largest = max(float(np.abs(w).max(initial=0.0)), float(np.abs(b).max(initial=0.0)))
            if largest > MAX_WEIGHT:
                raise PolicyModelError(f"{path}: layer {k} has a weight of {largest:.3g}, more "
                                       f"than {MAX_WEIGHT:g} (a diverged model)")
        try:
            params = ObservationParams(**meta["observation"])
        except (TypeError, KeyError, CaeError) as exc:
            raise PolicyModelError(f"{path}: bad observation parameters ({exc})") from None
        if meta.get("layout") != observation_layout(params):
            raise PolicyModelError(f"{path}: observation layout {meta.get('layout')!r} is not "
                                   f"this code's {observation_layout(params)!r}")
        try:
            return cls(layers, params, meta)
        except PolicyModelError as exc:  # the layers do not fit the observation: name the file
            raise PolicyModelError(f"{path}: {exc}") from None
