"""The SeaWave gymnasium environment.

Observation: {"pixels": {"front": HxWx3 uint8 (+ "wrist" if enabled)}, "agent_pos": float32[7]},
the layout LeRobot's `preprocess_observation` maps to observation.images.* / observation.state.
Each camera is rendered only when asked for (`front_camera`, `wrist_camera`): rendering is most of
a step's cost on a CPU, and a policy that reads one camera (or a built-in that reads none) need not
pay for the other. Cameras never touch the physics: the same episode plays the same either way.
Action: float32[7] end-effector deltas + gripper command (see seawave_sim/control.py).
Episodes end on (clean) success (terminated), on a physics failure (terminated,
info["physics_error"]) or at the time limit (truncated). info["is_success"] is clean success (the
skill's paper condition, exclusive target conditions and nothing else disturbed, see
seawave_sim/skills/base.py), info["paper_success"] the paper's target-only condition now.
`episode_record` sums an episode up for audit (both successes, physics error, MuJoCo warnings,
what was disturbed). `task` / `task_description` hold the instruction, drawn from the
instruction library's `split` ("test" by default: evaluation meets unseen instructions).
"""

from __future__ import annotations

from collections.abc import Sequence

import gymnasium as gym
import numpy as np

from seawave_sim.catalog import load_catalog
from seawave_sim.control import ACTION_HIGH, ACTION_LOW
from seawave_sim.scene import LEVELS, SKILLS, VARIANTS, Camera, EpisodeSpec, SpecError, check_choice
from seawave_sim.scene_gen import (
    DEFAULT_OBJECT_SET,
    complete_episode,
    load_default_library,
    sample_episode,
    skills_with_instructions,
)
from seawave_sim.sim import CONTROL_HZ, PhysicsError, Simulation
from seawave_sim.skills import get_skill

DEFAULT_EPISODE_LENGTH = 100  # control steps (10 s at 10 Hz); the slowest expert needs ~80


class SeaWaveEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": CONTROL_HZ}

    def __init__(
        self,
        level: int = 1,
        skills: Sequence[str] | None = None,
        variant: str = "standard",
        image_size: int = 224,
        episode_length: int = DEFAULT_EPISODE_LENGTH,
        episode_specs: Sequence[EpisodeSpec] | None = None,
        object_set: str = DEFAULT_OBJECT_SET,
        wrist_camera: bool = False,
        front_camera: bool = True,
        render_mode: str = "rgb_array",
        seed: int | None = None,
        split: str = "test",
        instruction_library: str | None = None,
    ):
        check_choice("level", level, LEVELS)
        check_choice("variant", variant, VARIANTS)
        self.skills = tuple(skills) if skills else SKILLS
        for s in self.skills:
            check_choice("skill", s, SKILLS)
        if not (16 <= int(image_size) <= 1024):
            raise SpecError(f"image_size must be in 16..1024, got {image_size}")
        if episode_length < 1:
            raise SpecError(f"episode_length must be >= 1, got {episode_length}")
        if render_mode not in self.metadata["render_modes"]:
            raise SpecError(f"render_mode must be one of {self.metadata['render_modes']}")
        load_catalog().set(object_set)  # fails early on an unknown object set
        check_choice("split", split, ("train", "test"))
        self.split = split
        self.library = load_default_library(instruction_library)
        if not episode_specs and not skills_with_instructions(self.library, level, split, self.skills):
            raise SpecError(f"no level-{level} {split} instructions for skills {list(self.skills)} in the library")
        self.level, self.variant, self.object_set = level, variant, object_set
        self.image_size = int(image_size)
        self.wrist_camera, self.front_camera = bool(wrist_camera), bool(front_camera)
        self.render_mode = render_mode
        self._max_episode_steps = int(episode_length)  # read by LeRobot's rollout via env.call
        self.episode_specs = list(episode_specs) if episode_specs else None
        self._spec_cursor = 0
        self._base_seed = seed
        self._episode_counter = 0

        image = gym.spaces.Box(0, 255, (self.image_size, self.image_size, 3), np.uint8)
        cams = {name: image for name in self.cameras}
        self.observation_space = gym.spaces.Dict(
            {
                "pixels": gym.spaces.Dict(cams),
                "agent_pos": gym.spaces.Box(-np.inf, np.inf, (7,), np.float32),
            }
        )
        self.action_space = gym.spaces.Box(ACTION_LOW, ACTION_HIGH, dtype=np.float32)
        self.sim: Simulation | None = None
        self.episode: EpisodeSpec | None = None
        self.task = self.task_description = ""
        self._steps = 0
        self._success = self._paper = False
        self.episode_record: dict = {}
        self._obs_cache = None

    # -- episode selection ---------------------------------------------------------------------
    def _next_episode(self, seed: int | None, options: dict) -> EpisodeSpec:
        if options.get("episode_spec") is not None:
            ep = options["episode_spec"]
            return ep if isinstance(ep, EpisodeSpec) else EpisodeSpec.from_dict(ep)
        if self.episode_specs:
            i = int(options.get("episode_index", seed if seed is not None else self._spec_cursor))
            self._spec_cursor = i + 1
            cam = Camera(self.image_size, self.image_size, self.wrist_camera)
            return complete_episode(self.episode_specs[i % len(self.episode_specs)], i, self.object_set, cam)
        if seed is None:
            seed = int(self.np_random.integers(0, 2**31 - 1))
        return sample_episode(
            seed,
            level=self.level,
            skills=self.skills,
            variant=self.variant,
            object_set=self.object_set,
            camera=Camera(self.image_size, self.image_size, self.wrist_camera),
            split=self.split,
            library=self.library,
        )

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        options = options or {}
        if seed is None and self._base_seed is not None and not self.episode_specs:
            seed = self._base_seed + self._episode_counter
        self._episode_counter += 1
        ep = self._next_episode(seed, options)
        if self.sim is not None:
            self.sim.close()
        skill = get_skill(ep.skill)
        self.sim = Simulation(ep.scene)
        names = [o.name for o in ep.scene.objects]
        self._target = names.index(ep.target) if ep.target else None
        self._reference = names.index(ep.reference) if ep.reference else None
        skill.setup(self.sim, self._target, self._reference)
        self.sim.record_initial_state()
        self.skill, self.episode = skill, ep
        self.task = self.task_description = ep.instruction
        self._steps = 0
        self.episode_record = {"success": False, "paper_success": False, "steps": 0, "success_step": None,
                               "paper_success_step": None, "physics_error": None, "mujoco_warnings": {},
                               "disturbed": [], "target_faults": []}
        self._update(self.skill.evaluate(self.sim, self._target, self._reference))
        self._obs_cache = None
        return self._obs(), self._info()

    def _update(self, outcome) -> None:
        self._success, self._paper = outcome.clean, outcome.paper
        rec = self.episode_record
        rec["steps"] = self._steps
        if outcome.paper and not rec["paper_success"]:
            rec["paper_success"], rec["paper_success_step"] = True, self._steps
        if outcome.clean and not rec["success"]:
            rec["success"], rec["success_step"] = True, self._steps
        if outcome.paper and not rec["success"]:  # why paper success was not clean
            rec["disturbed"], rec["target_faults"] = list(outcome.disturbed), list(outcome.target_faults)
        rec["mujoco_warnings"] = self.sim.warning_counts()

    # -- stepping ------------------------------------------------------------------------------
    def step(self, action):
        if self.sim is None:
            raise RuntimeError("call reset() before step()")
        action = np.asarray(action, dtype=np.float32).reshape(-1)
        if action.shape != (7,):
            raise ValueError(f"action must have 7 numbers (dx, dy, dz, droll, dpitch, dyaw, gripper), got {action.shape}")
        self._steps += 1
        info_extra = {}
        terminated = False
        if not np.isfinite(action).all():
            info_extra["physics_error"] = "non-finite action"
        else:
            try:
                self.sim.control_step(action)
                self._update(self.skill.evaluate(self.sim, self._target, self._reference))
                terminated = self._success
            except PhysicsError as e:
                info_extra["physics_error"] = str(e)
        if "physics_error" in info_extra:
            self._success = self._paper = False
            terminated = True
            self.episode_record.update(physics_error=info_extra["physics_error"], steps=self._steps,
                                       mujoco_warnings=self.sim.warning_counts())
        self._obs_cache = None
        truncated = not terminated and self._steps >= self._max_episode_steps
        reward = 1.0 if self._success else 0.0
        return self._obs(), reward, terminated, truncated, {**self._info(), **info_extra}

    def _obs(self):
        if self._obs_cache is None:
            pixels = {name: self.sim.render(name, self.image_size, self.image_size) for name in self.cameras}
            self._obs_cache = {"pixels": pixels, "agent_pos": self.sim.controller.state()}
        return self._obs_cache

    def _info(self) -> dict:
        return {"is_success": bool(self._success), "paper_success": bool(self._paper),
                "skill": self.episode.skill, "level": self.episode.level}

    @property
    def cameras(self) -> tuple[str, ...]:
        """The cameras each observation renders, in observation order."""
        return tuple(n for n, on in (("front", self.front_camera), ("wrist", self.wrist_camera)) if on)

    @property
    def target_index(self) -> int | None:
        """The simulation's object index of the instruction's object (None where it names none).
        Privileged state, for experts, training labels and diagnostics: never part of an observation."""
        return self._target

    @property
    def reference_index(self) -> int | None:
        """The object index of move_near's reference object (None for the other skills)."""
        return self._reference

    def render(self):
        """The front view (rendered on demand, e.g. for a rollout video, when observations lack it)."""
        if self.sim is None:
            return None
        pixels = self._obs()["pixels"]
        return pixels["front"] if "front" in pixels else self.sim.render("front", self.image_size, self.image_size)

    def scripted_expert(self):
        """The privileged-state expert for the current episode (an object with .act() and .done)."""
        return self.skill.expert(self.sim, self._target, self._reference)

    def close(self):
        if self.sim is not None:
            self.sim.close()
            self.sim = None
