"""Options of `seawave-generate` (draccus `--key=value` flags) and their validation."""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field
from pathlib import Path

from seawave_sim.control import MAX_DPOS, ORIENTATION_REFERENCES
from seawave_sim.scene import LEVELS, SKILLS, VARIANTS, SpecError
from seawave_sim.ray_cluster import RAY_MISSING, ray_installed
from seawave_sim.sim import CONTROL_HZ

BACKENDS = ("local", "ray")
VCODECS = ("libsvtav1", "h264", "hevc", "libaom-av1")
# settings that determine the episodes; a resumed run must use the same ones
IDENTITY_KEYS = ("repo_id", "levels", "skills", "variant", "object_set", "image_size", "fps", "seed",
                 "episode_length", "max_attempts", "vcodec", "wrist_camera", "expert_orientation",
                 "expert_noise")


class ConfigError(ValueError):
    """A flag value that cannot work; raised before any work starts."""


@dataclass
class GenerateConfig:
    repo_id: str = "local/seawave"  # Hub-style id: user/name
    root: str | None = None  # output folder (default: $HF_LEROBOT_HOME/<repo_id>)
    num_episodes: int = 100  # successful episodes to keep
    levels: list[int] = field(default_factory=lambda: [1])
    skills: list[str] = field(default_factory=lambda: list(SKILLS))
    variant: str = "standard"
    object_set: str = "paper_train"
    num_workers: int = 1  # worker processes on this machine (or Ray tasks in flight)
    image_size: int = 224
    wrist_camera: bool = False  # also record the hand camera as observation.images.wrist
    fps: int = CONTROL_HZ
    seed: int = 0
    episode_length: int = 100  # control steps before an attempt counts as failed
    max_attempts: int = 5  # fresh scenes tried per slot before it is skipped
    # episodes per committed shard: the unit of resume and of the output's files (pack_files)
    shard_size: int = 100
    planner_time_budget: float = 1.0  # s of RRTConnect per transit segment
    # measured | commanded: what the expert's rotation commands are measured from (PlannerConfig)
    expert_orientation: str = "measured"
    # m per control step: push the executed actions off the expert's path for a few steps and record
    # the expert's clean corrections (expert_noise.py); 0 records the clean expert
    expert_noise: float = 0.0
    vcodec: str = "libsvtav1"  # LeRobot's default; all listed codecs are in PyAV's wheels
    streaming_encoding: bool = True  # LeRobot encodes frames as they are added (no PNG round trip)
    # false: the final merge keeps each shard's mp4 and parquet files as they are (linear in the
    # dataset); true: LeRobot's packing into ~200 MB videos and ~100 MB parquet, which rewrites the
    # growing destination files once per shard (quadratic: BENCHMARKS.md). Frames are the same either way.
    pack_files: bool = False
    backend: str = "local"  # local | ray (pip install .[distributed])
    ray_address: str | None = None  # join a running cluster ("auto", "host:6379"); default: start one with num_workers CPUs
    push_to_hub: bool = False
    private: bool = False
    license: str = "apache-2.0"
    progress: bool = True

    @property
    def root_path(self) -> Path:
        if self.root:
            return Path(self.root).expanduser().resolve()
        from lerobot.utils.constants import HF_LEROBOT_HOME

        return Path(HF_LEROBOT_HOME) / self.repo_id

    def identity(self) -> dict:
        from seawave_sim.scene_gen import layout_version
        from seawave_sim.skills.base import EXPERT_VERSION

        d = asdict(self)
        return {**{k: d[k] for k in IDENTITY_KEYS}, "layout": layout_version(self.levels), "expert": EXPERT_VERSION}

    def validate(self) -> GenerateConfig:
        def need(ok: bool, msg: str):
            if not ok:
                raise ConfigError(msg)

        need(bool(re.fullmatch(r"[\w.-]+/[\w.-]+", self.repo_id or "")), f"--repo_id must look like 'user/name', got {self.repo_id!r}")
        need(isinstance(self.num_episodes, int) and self.num_episodes >= 1, f"--num_episodes must be >= 1, got {self.num_episodes}")
        need(bool(self.levels), "--levels must name at least one level, e.g. --levels='[1,2]'")
        for lv in self.levels:
            need(lv in LEVELS, f"--levels: unknown level {lv!r}; choose from {list(LEVELS)}")
        need(len(set(self.levels)) == len(self.levels), f"--levels has duplicates: {self.levels}")
        need(bool(self.skills), "--skills must name at least one skill, e.g. --skills='[pick]'")
        for s in self.skills:
            need(s in SKILLS, f"--skills: unknown skill {s!r}; choose from {list(SKILLS)}")
        need(len(set(self.skills)) == len(self.skills), f"--skills has duplicates: {self.skills}")
        need(self.variant in VARIANTS, f"--variant must be one of {list(VARIANTS)}, got {self.variant!r}")
        from seawave_sim.catalog import load_catalog

        try:
            load_catalog().set(self.object_set)
        except SpecError as e:  # the catalog's own message names the valid sets
            raise ConfigError(f"--object_set: {e}") from None
        need(1 <= self.num_workers <= 256, f"--num_workers must be in 1..256, got {self.num_workers}")
        need(16 <= self.image_size <= 1024, f"--image_size must be in 16..1024, got {self.image_size}")
        need(self.fps == CONTROL_HZ, f"--fps must be {CONTROL_HZ}: SeaWave's controller (and every recorded action) runs at {CONTROL_HZ} Hz")
        need(self.seed >= 0, f"--seed must be >= 0, got {self.seed}")
        need(1 <= self.episode_length <= 10_000, f"--episode_length must be in 1..10000, got {self.episode_length}")
        need(1 <= self.max_attempts <= 100, f"--max_attempts must be in 1..100, got {self.max_attempts}")
        need(1 <= self.shard_size <= 10_000, f"--shard_size must be in 1..10000, got {self.shard_size}")
        need(0 < self.planner_time_budget <= 60, f"--planner_time_budget must be in (0, 60] s, got {self.planner_time_budget}")
        need(self.expert_orientation in ORIENTATION_REFERENCES,
             f"--expert_orientation must be one of {list(ORIENTATION_REFERENCES)}, got {self.expert_orientation!r}")
        need(0 <= self.expert_noise <= MAX_DPOS,
             f"--expert_noise must be in [0, {MAX_DPOS}] m per control step (the action limit), got {self.expert_noise}")
        need(self.vcodec in VCODECS, f"--vcodec must be one of {list(VCODECS)}, got {self.vcodec!r}")
        need(self.backend in BACKENDS, f"--backend must be one of {list(BACKENDS)}, got {self.backend!r}")
        root = self.root_path
        need(not root.exists() or root.is_dir(), f"--root {root} exists and is not a folder")
        if root.exists() and any(root.iterdir()) and not (root / "meta" / "seawave_generation.json").exists():
            raise ConfigError(f"--root {root} is a non-empty folder that is not a seawave-generate dataset; choose another --root")
        from seawave_sim.datagen.episode import valid_combos

        combos = valid_combos(tuple(self.levels), tuple(self.skills), self.variant, self.object_set)
        need(bool(combos), f"no episodes can be generated for --levels={self.levels} x --skills={self.skills} "
             "(door skills exist at levels 1-2 only)")
        # found, not imported (ray_backend imports this module, not the other way round)
        need(self.backend != "ray" or ray_installed(), RAY_MISSING)
        return self
