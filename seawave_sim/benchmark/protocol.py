"""The paper's evaluation protocol: which episodes every policy meets, and how rates are reported.

Episode k of task T is a pure function of (protocol_seed, T, k): its scene seed is a hash of the
three, so any policy, batch size or rerun meets exactly the same episodes, and a prefix of the
protocol (a smaller --n_episodes) is a subset of the full one.

Skills are stratified: each level's episodes run through the skills the level offers in blocks,
each block a fixed shuffle of all of them, so every level (and every level inside a robustness
scenario) holds equal shares and any prefix is balanced to within one episode per skill.
"""

from __future__ import annotations

import hashlib
import json
import math

from seawave_sim.benchmark.config import PROTOCOL_SEED  # noqa: F401  (defined where --help can read it)
from seawave_sim.lerobot_env import LEVEL_TASKS, TASKS, VARIANT_TASKS
from seawave_sim.scene import Camera, EpisodeSpec, SpecError
from seawave_sim.scene_gen import complete_episode, load_default_library, sample_episode

# Table "RM_eval": 95 episodes per level; Table "robustness": 120 per scenario, 40 per level 2-4.
PAPER_EPISODES = {**{t: 95 for t in LEVEL_TASKS}, **{t: 120 for t in VARIANT_TASKS}}
VARIANT_LEVELS = (2, 3, 4)

# The paper's own numbers (%), shown beside ours for reference.
PAPER_RM_EVAL = {
    "BC-Z": (41.05, 32.63, 23.16, 25.26, 30.53),
    "Gato": (34.74, 30.53, 23.16, 20.00, 27.11),
    "RT-1": (67.38, 49.47, 38.95, 34.74, 47.64),
    "Surfer": (74.74, 61.05, 45.26, 37.89, 54.74),
}
PAPER_ROBUSTNESS = {  # seen / unseen backgrounds / changing lights / distractors
    "BC-Z": (27.02, 19.17, 18.33, 21.67),
    "Gato": (24.56, 20.83, 23.33, 16.67),
    "RT-1": (41.05, 38.33, 40.83, 35.00),
    "Surfer": (48.07, 46.67, 45.83, 40.83),
}


def expand_tasks(tasks: list[str]) -> list[str]:
    """Validate task names (before any episode runs) and expand all_levels into its four levels."""
    out: list[str] = []
    for t in tasks:
        if t not in TASKS:
            raise SpecError(f"unknown SeaWave task {t!r}; valid tasks: {', '.join(TASKS)}")
        for x in LEVEL_TASKS if t == "all_levels" else (t,):
            if x not in out:
                out.append(x)
    return out


def task_level_variant(task: str, k: int) -> tuple[int, str]:
    if task in LEVEL_TASKS:
        return int(task[-1]), "standard"
    # interleave levels 2, 3, 4 so every prefix of a robustness scenario stays balanced
    return VARIANT_LEVELS[k % 3], task


def episode_seed(protocol_seed: int, task: str, k: int, attempt: int = 0) -> int:
    h = hashlib.sha256(f"seawave-protocol/{protocol_seed}/{task}/{k}/{attempt}".encode()).digest()
    return int.from_bytes(h[:4], "little") & 0x7FFFFFFF


def spec_hash(spec: EpisodeSpec) -> str:
    """What makes two episodes the same (the camera is a rendering choice, not the episode)."""
    d = spec.to_dict()
    d["scene"].pop("camera", None)
    return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]


def protocol_skill(task: str, k: int, offered, protocol_seed: int = PROTOCOL_SEED) -> str:
    """The skill of episode k: the level's j-th episode (j counts this level's episodes in the
    task) takes slot j % S of block j // S, each block a seeded shuffle of the S offered skills."""
    offered = sorted(offered)
    if task in LEVEL_TASKS:
        stream, j = task, k
    else:  # robustness scenarios interleave levels 2, 3, 4: balance each level's own episodes
        stream, j = f"{task}/level_{VARIANT_LEVELS[k % len(VARIANT_LEVELS)]}", k // len(VARIANT_LEVELS)
    block, slot = divmod(j, len(offered))
    key = f"seawave-protocol-skills/{protocol_seed}/{stream}/{block}/".encode()
    order = sorted(offered, key=lambda s: hashlib.sha256(key + s.encode()).digest())
    return order[slot]


def protocol_episode(task: str, k: int, protocol_seed: int = PROTOCOL_SEED, skills=None,
                     object_set: str = "paper_train", image_size: int = 224, library=None) -> EpisodeSpec:
    """Episode k of a task: its stratified skill, a test-split instruction from the library
    (default: the shipped one) and a scene generated for it, all fixed by (protocol_seed, task, k)."""
    from seawave_sim.scene import SKILLS
    from seawave_sim.scene_gen import skills_with_instructions

    level, variant = task_level_variant(task, k)
    lib = library if library is not None else load_default_library()
    offered = skills_with_instructions(lib, level, "test", tuple(skills or SKILLS))
    if not offered:
        raise SpecError(f"the instruction library has no level-{level} test instructions for skills "
                        f"{list(skills or SKILLS)}")
    return sample_episode(episode_seed(protocol_seed, task, k), level=level, skills=skills, variant=variant,
                          object_set=object_set, camera=Camera(image_size, image_size, False), split="test",
                          library=lib, skill=protocol_skill(task, k, offered, protocol_seed))


def protocol_episodes(task: str, n: int, **kw) -> list[EpisodeSpec]:
    if kw.get("library") is None:  # parse the shipped library once, not once per episode
        kw["library"] = load_default_library()
    return [protocol_episode(task, k, **kw) for k in range(n)]


def complete_file_specs(specs: list[EpisodeSpec], protocol_seed: int, object_set: str, image_size: int):
    """User episodes without a scene get one generated now, so results.json records it and every
    policy meets the same one."""
    cam = Camera(image_size, image_size, False)
    return [complete_episode(s, episode_seed(protocol_seed, "episode_specs", k), object_set, cam)
            for k, s in enumerate(specs)]


def specs_for_task(specs: list[EpisodeSpec], task: str) -> list[EpisodeSpec]:
    """The episodes of a user spec file that belong to a task (by level and variant)."""
    if task in LEVEL_TASKS:
        return [s for s in specs if s.level == int(task[-1]) and s.variant == "standard"]
    return [s for s in specs if s.variant == task]


def tasks_in_specs(specs: list[EpisodeSpec]) -> list[str]:
    found = {f"level_{s.level}" if s.variant == "standard" else s.variant for s in specs}
    return [t for t in TASKS if t in found]


def wilson(k: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """95% Wilson score interval for k successes in n trials (sane at k=0 and k=n, unlike Wald)."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))
