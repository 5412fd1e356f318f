"""``evaluate(..., safety=True)``: the actor's commands pass the safety layer, as in the node."""
import numpy as np

from cae_explore.policy.actor import NumpyActor
from cae_explore.policy.evaluate import evaluate
from cae_explore.policy.observation import ObservationParams

WALL_AHEAD = """\
name: wall_ahead
laser: urg04lx
start: [1.0, 0.0, 0.0]
goal: [1.0, 3.0]
walls:
- [[-1, -4], [4, -4], [4, 4], [-1, 4], [-1, -4]]
"""


def full_speed_ahead(path):
    """An actor that ignores its observation: tanh(10) ~ 1 -> v_max, w 0."""
    params = ObservationParams()
    weights = np.zeros((2, params.size), np.float32)
    NumpyActor([(weights, np.array([10.0, 0.0], np.float32))], params).save(path)
    return path


def test_the_safety_layer_stops_an_actor_that_drives_into_a_wall(tmp_path):
    world = tmp_path / "wall_ahead.yaml"
    world.write_text(WALL_AHEAD)
    model = full_speed_ahead(tmp_path / "ahead.npz")
    alone = evaluate(model, world, episodes=2, max_steps=100)
    assert alone.collision == 1.0                  # 3 m to the wall at 0.5 m/s: hit by 6 s
    guarded = evaluate(model, world, episodes=2, max_steps=100, safety=True)
    assert guarded.collision == 0.0 and guarded.timeout == 1.0
    assert guarded.model == "ahead.npz + safety layer"
