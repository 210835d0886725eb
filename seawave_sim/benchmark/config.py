"""`seawave-benchmark`'s options, in a module light enough to answer `--help` at once (entry.py)."""

from __future__ import annotations

from dataclasses import dataclass

PROTOCOL_SEED = 20231115  # the protocol's episodes are a function of this seed (benchmark/protocol.py)

DEFAULT_TASKS = ["all_levels", "unseen_background", "changing_lights", "distractors"]


@dataclass
class BenchmarkConfig:
    policies: list[str] | None = None  # expert | blind | blind:<program> | random | checkpoint folder; default [expert, blind, random]
    floor: bool = True  # add the blind floor when --policies lacks it
    tasks: list[str] | None = None  # default: the whole protocol (or the tasks in --episode_specs)
    n_episodes: int | None = None  # per task; default: the paper's 95 per level, 120 per scenario
    output_dir: str = "outputs/seawave_benchmark"
    protocol_seed: int = PROTOCOL_SEED
    batch_size: int = 2  # sub-envs per vector env (one per core is the sweet spot on CPU)
    use_async_envs: bool = True  # LeRobot's choice: AsyncVectorEnv when batch_size > 1
    image_size: int = 224
    wrist_camera: bool | None = None  # render the hand camera; default: when a checkpoint reads observation.images.wrist
    front_camera: bool | None = None  # render the front camera; default: when a checkpoint reads observation.images.front
    episode_length: int = 100
    skills: list[str] | None = None
    object_set: str = "paper_train"
    episode_specs: str | None = None  # JSONL of episode specs to run instead of generated ones
    instructions: str | None = None  # instruction library JSONL (default: the shipped one); test split
    device: str | None = None  # checkpoint policies; default: the checkpoint's own
    chart: bool = True
    backend: str = "local"  # local | ray: one Ray task per episode (pip install .[distributed])
    ray_address: str | None = None  # join a running cluster ("auto", "host:6379"); default: start one, batch_size CPUs
    ray_gpus_per_task: float = 0.0  # GPUs each Ray task holds (checkpoint policies on GPU nodes), e.g. 0.25
