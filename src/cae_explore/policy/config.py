"""The training hyperparameters, in one typed place: TD3's and the training run's.

Torch-free, so that the command line and the model cards read the defaults without
loading torch.
"""
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import ParameterError
from ..params import check_bool, check_choice, check_int, check_number
from .rewards import REWARD_KINDS, TTC_ZONE_SPEEDS, RewardParams

EVAL_MAX_STEPS = 300  # an evaluation episode's limit in 0.1 s steps (30 s), our choice


@dataclass(frozen=True)
class TD3Config:
    """Hyperparameters (DRL-robot-navigation's values unless said; sizes from its IR-SIM
    variant, which trains better)."""

    hidden1: int = 400
    hidden2: int = 300
    actor_lr: float = 1e-4
    critic_lr: float = 1e-4
    gamma: float = 0.99
    tau: float = 0.005
    policy_noise: float = 0.2
    noise_clip: float = 0.5
    policy_delay: int = 2
    batch_size: int = 40
    buffer_size: int = 1_000_000
    exploration_noise: float = 0.2   # constant, as the IR-SIM variant (tanh units)
    learning_starts: int = 2000      # random actions before the first update (our choice)

    def __post_init__(self):
        for name in ("hidden1", "hidden2", "policy_delay", "batch_size", "buffer_size"):
            check_int(f"td3.{name}", getattr(self, name), 1, 10 ** 9)
        check_int("td3.learning_starts", self.learning_starts, 0, 10 ** 9)
        for name in ("actor_lr", "critic_lr"):
            check_number(f"td3.{name}", getattr(self, name), 0, 1, low_open=True)
        check_number("td3.gamma", self.gamma, 0, 1, high_open=True)
        check_number("td3.tau", self.tau, 0, 1, low_open=True)
        for name in ("policy_noise", "noise_clip", "exploration_noise"):
            check_number(f"td3.{name}", getattr(self, name), 0, 2)


@dataclass(frozen=True)
class TrainConfig:
    world: str
    out: str
    reward: str = "static"
    steps: int = 300_000
    seed: int = 0
    init: str = None                 # checkpoint to start from (transfer learning)
    checkpoint_every: int = 10_000
    curriculum_start: float = 2.0
    curriculum_end: float = 8.0
    curriculum_steps: int = 100_000
    # After a transfer (init set) the critics first re-learn values under the new reward
    # for this many steps while the actor stays as it was (our choice: stale values would
    # otherwise pull the pretrained actor off course in the first updates).
    critic_warmup: int = 10_000
    # The policy also sees the bins of the scan motion_lag s before (observation.motion_cue,
    # observation.motion_lag); a transfer must keep its initial model's layout, and may
    # change the lag (the cue then means another interval; said in the log).
    motion_cue: bool = False
    motion_lag: float = 0.1
    # The policy also sees the laser tracker's nearest people (observation.people; 0: none);
    # a transfer from a model without them starts with zero weights on them.
    people: int = 0
    # Stop (with a checkpoint and the actor saved) once the job's wall time, resumed parts
    # included, reaches this many minutes; 0: no limit (training runs with a wall-time budget).
    max_minutes: float = 0.0
    # Per-step cost added to the transfer reward (rewards.RewardParams.time_penalty).
    time_penalty: float = 0.0
    # Per-step costs of a person or obstacle in the TTC danger / warning zone
    # (rewards.RewardParams.c_danger, c_warning), at their reward defaults.
    c_danger: float = RewardParams.c_danger
    c_warning: float = RewardParams.c_warning
    # Reward per metre of progress toward the goal, the potential field's attraction
    # (rewards.RewardParams.k_att), at its reward default.
    k_att: float = RewardParams.k_att
    # How the TTC zones are sized (rewards.RewardParams.ttc_zone_speed).
    ttc_zone_speed: str = "robot"
    # Cost of the step an episode times out, shaped reward only
    # (rewards.RewardParams.timeout_penalty).
    timeout_penalty: float = 0.0
    # Keep the numpy actor every this many steps in snapshots/ (0: only the last one).
    snapshot_every: int = 0
    # Demonstrations (training only; the policy never sees ground truth): before training,
    # this many episodes driven by the constant-velocity planner (policy.privileged, which
    # sees the simulator's people) fill a buffer of their own, under the training reward;
    # the first demo_steps steps' batches take a share of them that falls linearly from
    # demo_fraction to 0 (0 episodes: none). Our choice, after DDPGfD (Vecerik et al.
    # 2017), which keeps demonstrations in the replay.
    demo_episodes: int = 0
    demo_fraction: float = 0.25
    demo_steps: int = 20_000
    # Shielded training: every action passes the laser tracker and the time-to-collision
    # shield, then the safety layer, as the policy node drives (safety.Shield), and the
    # replay keeps the action the robot was sent (backing off as standing: the actor's
    # speeds start at 0). Our choice, after shielded reinforcement learning (Alshiekh et
    # al. 2018): the critic does not learn that moving among people means contact.
    shield: bool = False
    td3: TD3Config = field(default_factory=TD3Config)

    def __post_init__(self):
        check_choice("train.reward", self.reward, set(REWARD_KINDS))
        if self.init is not None and not Path(self.init).is_file():
            raise ParameterError(f"train.init: {self.init}: no such checkpoint file")
        check_int("train.steps", self.steps, 1, 10 ** 9)
        check_int("train.seed", self.seed, 0, 2 ** 31)
        check_int("train.checkpoint_every", self.checkpoint_every, 1, 10 ** 9)
        check_number("train.curriculum_start", self.curriculum_start, 0, 1000, "m")
        check_number("train.curriculum_end", self.curriculum_end, self.curriculum_start, 1000, "m")
        check_int("train.curriculum_steps", self.curriculum_steps, 1, 10 ** 9)
        check_int("train.critic_warmup", self.critic_warmup, 0, 10 ** 9)
        check_bool("train.motion_cue", self.motion_cue)
        check_number("train.motion_lag", self.motion_lag, 0, 1, "s", low_open=True)
        check_int("train.people", self.people, 0, 64)
        check_number("train.max_minutes", self.max_minutes, 0, 1e6, "min")
        check_number("train.time_penalty", self.time_penalty, 0, 1e4, "per step")
        check_number("train.c_danger", self.c_danger, 0, 1e4, "per step")
        check_number("train.c_warning", self.c_warning, 0, 1e4, "per step")
        check_number("train.k_att", self.k_att, 0, 1e4, "per m")
        check_number("train.timeout_penalty", self.timeout_penalty, 0, 1e4)
        check_int("train.snapshot_every", self.snapshot_every, 0, 10 ** 9)
        check_int("train.demo_episodes", self.demo_episodes, 0, 10 ** 6)
        check_number("train.demo_fraction", self.demo_fraction, 0, 1)
        check_int("train.demo_steps", self.demo_steps, 0, 10 ** 9)
        check_bool("train.shield", self.shield)
        check_choice("train.ttc_zone_speed", self.ttc_zone_speed, set(TTC_ZONE_SPEEDS))
