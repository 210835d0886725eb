"""One expert attempt in full physics, recorded in memory, judged by the skill's predicate."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from seawave_sim.datagen.expert_noise import ExpertNoise
from seawave_sim.env import SeaWaveEnv
from seawave_sim.planning import PlannedExpert, PlannerConfig, PlanningFailed
from seawave_sim.scene import Camera, EpisodeSpec, SpecError
from seawave_sim.scene_gen import sample_episode
from seawave_sim.sim import PhysicsError

STATE_NAMES = ["x", "y", "z", "roll", "pitch", "yaw", "gripper"]
ACTION_NAMES = ["dx", "dy", "dz", "droll", "dpitch", "dyaw", "gripper"]
CAMERAS = ("front", "wrist")  # the workspace camera, then the optional hand camera


def features(image_size: int, wrist_camera: bool = False) -> dict:
    video = {"dtype": "video", "shape": (image_size, image_size, 3), "names": ["height", "width", "channels"]}
    cameras = CAMERAS if wrist_camera else CAMERAS[:1]
    return {
        **{f"observation.images.{cam}": dict(video) for cam in cameras},
        "observation.state": {"dtype": "float32", "shape": (7,), "names": STATE_NAMES},
        "action": {"dtype": "float32", "shape": (7,), "names": ACTION_NAMES},
    }


@lru_cache(maxsize=32)
def valid_combos(levels: tuple, skills: tuple, variant: str, object_set: str) -> tuple:
    """The (level, skill) pairs the scene generator can produce (e.g. door skills have no
    level-3/4 instructions: their instructions name a target object), probed once."""
    out = []
    for lv in levels:
        for s in skills:
            for seed in range(3):  # a few seeds: one scene can fail to place its objects
                try:
                    sample_episode(seed, level=lv, skills=[s], variant=variant, object_set=object_set,
                                   camera=Camera(32, 32, False))
                except SpecError:
                    continue
                out.append((int(lv), s))
                break
    return tuple(out)


def slot_task(slot: int, combos) -> tuple[int, str]:
    """Slots cycle through skills, then levels, so any prefix of the dataset is balanced."""
    lv, s = combos[slot % len(combos)]
    return int(lv), s


def attempt_seed(seed: int, slot: int, attempt: int) -> int:
    """Scene seed of attempt `attempt` at `slot`: independent of worker count and shard layout."""
    return int(np.random.SeedSequence([seed, slot, attempt]).generate_state(1)[0] & 0x7FFFFFFF)


@dataclass
class Attempt:
    spec: EpisodeSpec
    seed: int
    task: str = ""
    images: list = field(default_factory=list)  # one {camera: HxWx3} dict per frame
    states: list = field(default_factory=list)
    actions: list = field(default_factory=list)
    success: bool = False
    reason: str = ""  # why it failed: ik, no_path, physics, not_clean (paper condition only), timeout
    timing: dict = field(default_factory=dict)
    plan_stats: dict = field(default_factory=dict)


def make_spec(cfg, slot: int, attempt: int) -> tuple[EpisodeSpec, int]:
    level, skill = slot_task(slot, valid_combos(tuple(cfg.levels), tuple(cfg.skills), cfg.variant, cfg.object_set))
    seed = attempt_seed(cfg.seed, slot, attempt)
    spec = sample_episode(seed, level=level, skills=[skill], variant=cfg.variant,
                          object_set=cfg.object_set, camera=Camera(cfg.image_size, cfg.image_size, False))
    return spec, seed


def run_attempt(spec: EpisodeSpec, seed: int, image_size: int, episode_length: int,
                planner: PlannerConfig | None = None, record: bool = True, scripted: bool = False,
                wrist_camera: bool = False, noise: ExpertNoise | None = None) -> Attempt:
    """Roll the planned expert out in SeaWaveEnv; frames are (observation_t, action_t) until the
    step on which the success predicate first holds (the env terminates there). With `noise`, the
    env is stepped with action_t plus a push (expert_noise.py) and action_t is what is recorded."""
    env = SeaWaveEnv(level=spec.level, skills=[spec.skill], image_size=image_size,
                     episode_length=episode_length, variant=spec.variant, wrist_camera=wrist_camera)
    out = Attempt(spec=spec, seed=seed)
    t_render = [0.0]
    t_setup = 0.0
    t0 = time.perf_counter()
    try:
        obs, _ = env.reset(options={"episode_spec": spec})
        render = env.sim.render

        def timed_render(*a, **k):  # physics and rendering are timed apart
            t = time.perf_counter()
            img = render(*a, **k)
            t_render[0] += time.perf_counter() - t
            return img

        env.sim.render = timed_render
        out.task = env.task
        t_setup = time.perf_counter() - t0
        plan = env.skill.expert_plan(env.sim, env.target_index, env.reference_index)
        # scripted=True: the skill's plain waypoint expert, the baseline the planner is compared to
        expert = env.scripted_expert() if scripted else PlannedExpert(env.sim, plan, env.target_index, planner, seed=seed)
        info = {"is_success": False}
        pushes = (noise or ExpertNoise()).pushes(seed, episode_length)
        for t in range(episode_length):
            action = expert.act()
            if record:
                out.images.append(dict(obs["pixels"]))
                out.states.append(obs["agent_pos"].copy())
                out.actions.append(action)
            obs, _, terminated, truncated, info = env.step(action + pushes[t])
            if terminated or truncated:
                break
        out.success = bool(info["is_success"])  # clean success: the paper's condition and nothing else disturbed
        rec = env.episode_record
        out.reason = "" if out.success else ("physics" if rec.get("physics_error") else
                                             "not_clean" if rec.get("paper_success") else "timeout")
        out.plan_stats = dict(getattr(expert, "stats", {}))
    except PlanningFailed as e:
        out.reason = e.reason
        out.plan_stats = {}
    except PhysicsError:
        out.reason = "physics"
    finally:
        env.close()
    total = time.perf_counter() - t0
    plan = out.plan_stats.get("plan_s", 0.0) + out.plan_stats.get("ik_s", 0.0)
    # setup = scene build + settling + first render; physics = stepping incl. the controller's IK
    out.timing = {"setup_s": t_setup, "plan_s": plan, "render_s": t_render[0],
                  "physics_s": max(0.0, total - t_setup - plan - t_render[0]), "total_s": total}
    return out
