"""The `seawave` env type for LeRobot (`--env.type=seawave`).

`--env.task` names a level (level_1 .. level_4), a robustness variant (unseen_background,
changing_lights, distractors: levels 2-4 mixed, as in the paper's robustness table), or
all_levels, which returns one suite per level so LeRobot's eval prints per-level aggregates.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium as gym
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.envs.configs import EnvConfig
from lerobot.envs.utils import _LazyAsyncVectorEnv, freeze_after_episode_end
from lerobot.utils.constants import ACTION, OBS_IMAGES, OBS_STATE

from seawave_sim.scene import SKILLS, SpecError

LEVEL_TASKS = ("level_1", "level_2", "level_3", "level_4")
VARIANT_TASKS = ("unseen_background", "changing_lights", "distractors")
TASKS = (*LEVEL_TASKS, *VARIANT_TASKS, "all_levels")


def task_suites(task: str) -> list[tuple[str, list[dict]]]:
    """(suite name, [env kwargs per task id]) for an --env.task value."""
    if task in LEVEL_TASKS:
        return [(task, [dict(level=int(task[-1]), variant="standard")])]
    if task in VARIANT_TASKS:
        return [(task, [dict(level=lvl, variant=task) for lvl in (2, 3, 4)])]
    if task == "all_levels":
        return [(t, [dict(level=int(t[-1]), variant="standard")]) for t in LEVEL_TASKS]
    raise SpecError(f"unknown SeaWave task {task!r}; valid tasks: {', '.join(TASKS)}")


@EnvConfig.register_subclass("seawave")
@dataclass
class SeaWaveEnvConfig(EnvConfig):
    task: str | None = "level_1"
    fps: int = 10
    episode_length: int = 100
    image_size: int = 224
    skills: list[str] | None = None  # default: all 8
    wrist_camera: bool = False
    front_camera: bool = True  # false: render only the hand camera (a policy that reads only it)
    episode_specs: str | None = None  # JSONL file of episode specs (see README)
    object_set: str = "paper_train"
    seed: int | None = None
    split: str = "test"  # instruction split: evaluation uses the unseen test instructions
    instruction_library: str | None = None  # a JSONL from seawave-instructions (default: the shipped one)
    features: dict[str, PolicyFeature] = field(default_factory=dict)
    features_map: dict[str, str] = field(default_factory=dict)

    def __post_init__(self):
        task_suites(self.task or "")  # validate early, with the list of valid tasks
        for s in self.skills or ():
            if s not in SKILLS:
                raise SpecError(f"unknown skill {s!r}; valid skills: {', '.join(SKILLS)}")
        if self.split not in ("train", "test"):
            raise SpecError(f"unknown split {self.split!r}; valid splits: train, test")
        if self.fps != 10:
            raise SpecError("SeaWave runs its controller at 10 Hz; --env.fps must be 10")
        h = w = self.image_size
        self.features = {
            ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(7,)),
            "agent_pos": PolicyFeature(type=FeatureType.STATE, shape=(7,)),
        }
        self.features_map = {ACTION: ACTION, "agent_pos": OBS_STATE}
        for name, on in (("front", self.front_camera), ("wrist", self.wrist_camera)):
            if on:
                self.features[f"pixels/{name}"] = PolicyFeature(type=FeatureType.VISUAL, shape=(h, w, 3))
                self.features_map[f"pixels/{name}"] = f"{OBS_IMAGES}.{name}"

    @property
    def gym_kwargs(self) -> dict:
        return dict(
            skills=self.skills,
            image_size=self.image_size,
            episode_length=self.episode_length,
            object_set=self.object_set,
            wrist_camera=self.wrist_camera,
            front_camera=self.front_camera,
            split=self.split,
            instruction_library=self.instruction_library,
        )

    def _episode_specs(self, level: int, variant: str):
        if not self.episode_specs:
            return None
        from seawave_sim.instructions.library import load_episode_specs

        specs = [e for e in load_episode_specs(self.episode_specs) if e.level == level and e.variant == variant]
        return specs or None

    def create_envs(self, n_envs: int, use_async_envs: bool = False) -> dict[str, dict[int, gym.vector.VectorEnv]]:
        from seawave_sim.env import SeaWaveEnv

        out: dict[str, dict[int, gym.vector.VectorEnv]] = {}
        for suite, task_list in task_suites(self.task):
            out[suite] = {}
            for task_id, kw in enumerate(task_list):
                specs = self._episode_specs(kw["level"], kw["variant"])

                def make(kw=kw, specs=specs):
                    return SeaWaveEnv(**self.gym_kwargs, **kw, episode_specs=specs, seed=self.seed)

                fns = [make] * n_envs
                if use_async_envs and n_envs > 1:
                    # LeRobot's lazy async env (as LIBERO uses): workers start when the suite is
                    # evaluated (all_levels: n_envs processes, not 4 x n_envs), with forkserver
                    out[suite][task_id] = _LazyAsyncVectorEnv(fns)
                else:
                    # frozen after its episode ends, a sub-env stops simulating (and auto-resetting
                    # into a discarded episode) while the rest of the batch finishes
                    out[suite][task_id] = gym.vector.SyncVectorEnv([freeze_after_episode_end(f) for f in fns])
        return out
