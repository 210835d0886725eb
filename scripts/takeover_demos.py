r"""Recovery demonstrations from the policy's own states (DAgger-style takeover; EXPERIMENTS series E).

    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/takeover_demos.py CKPT OUT_ROOT REPO_ID N_EPISODES \
        [--seed=11] [--num_workers=2] [--first_step=4] [--last_step=24] [--image_size=96] [--shard_size=50]

Why: series D/E measured that a trained policy stalls 4-8 cm beside the target with the hand low,
where no demonstration ever was (the expert is always centred there), and its target head then
reads "the object is under the hand". The clean expert's demonstrations never show that state, nor
the way out of it. Here the checkpoint drives each episode for k control steps (k drawn per episode
in [first_step, last_step]); then the planned expert takes over from whatever state the policy left
(its plan starts from the measured arm and object poses, so a missed approach is re-approached) and
finishes the episode. Only the expert's part is recorded: its observations, its actions and the
`observation.environment_state` labels measured live. Episodes the expert cannot finish cleanly
are redrawn, as in `seawave-generate`.

The output is a hand-camera-only SeaWave dataset in shards of --shard_size episodes
(OUT_ROOT.shards/shard-NNNNNNN, each written and renamed atomically: an interrupted run resumes at
the first missing shard), combined at the end into OUT_ROOT with `seawave_sim.reproduce.combine`.
The records in meta/seawave_episodes.jsonl carry the policy's prefix actions ("takeover"), so the
episode is reproducible from its spec; `seawave-replay` and `env_state` do not replay such
episodes (they start from the spec's reset).
"""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import shutil
import subprocess
import sys
from pathlib import Path

SKILLS = ["pick", "place", "move_near", "push_aside"]
LEVELS = [1, 2, 3, 4]
OPTIONS = ("seed", "num_workers", "first_step", "last_step", "image_size", "shard_size")


def _args(argv):
    if {"--help", "-h"} & set(argv):
        print(__doc__)
        raise SystemExit(0)
    pos = [a for a in argv if not a.startswith("--")]
    flags = [a[2:].split("=", 1) for a in argv if a.startswith("--")]
    bad = [f"--{f[0]}" for f in flags if len(f) != 2 or f[0] not in OPTIONS or not f[1].lstrip("-").isdigit()]
    if len(pos) != 4 or bad or not pos[3].isdigit():
        why = f"unknown or malformed {', '.join(bad)} (options: {', '.join('--' + o + '=INT' for o in OPTIONS)})" \
            if bad else "CKPT OUT_ROOT REPO_ID N_EPISODES are required, N_EPISODES an integer"
        print(f"takeover_demos: {why}\n{__doc__}", file=sys.stderr)
        raise SystemExit(2)
    return pos[0], Path(pos[1]), pos[2], int(pos[3]), {k: int(v) for k, v in flags}


def _features(image_size: int):
    from seawave_sim.datagen.env_state import ENV_STATE_KEY, ENV_STATE_NAMES
    from seawave_sim.datagen.episode import features

    f = features(image_size, wrist_camera=True)
    del f["observation.images.front"]
    f[ENV_STATE_KEY] = {"dtype": "float32", "shape": (8,), "names": ENV_STATE_NAMES}
    return f


def _episode(lp, spec, seed, k, planner, image_size):
    """(frames, prefix actions, success, instruction): the policy for k steps, then the expert, recorded."""
    import numpy as np
    import torch

    from seawave_sim.datagen.env_state import frame_env_state
    from seawave_sim.env import SeaWaveEnv
    from seawave_sim.planning import PlannedExpert, PlanningFailed
    from seawave_sim.sim import PhysicsError
    from lerobot.envs.utils import preprocess_observation

    pre, post, env_pre = (lp.processors[n] for n in ("preprocessor", "postprocessor", "env_preprocessor"))
    env = SeaWaveEnv(level=spec.level, skills=[spec.skill], image_size=image_size, variant=spec.variant,
                     front_camera=False, wrist_camera=True)
    frames, prefix = [], []
    try:
        obs, _ = env.reset(options={"episode_spec": spec})
        lp.policy.reset()
        for _ in range(k):
            o = preprocess_observation({"pixels": {c: v[None] for c, v in obs["pixels"].items()},
                                        "agent_pos": obs["agent_pos"][None]})
            o["task"] = [env.task]
            with torch.inference_mode():
                action = post(lp.policy.select_action(pre(env_pre(o)))).squeeze(0).numpy().astype(np.float32)
            prefix.append(action.tolist())
            obs, _, term, trunc, _ = env.step(action)
            if term or trunc:
                return [], prefix, False, env.task  # the policy finished (or ended) it alone: nothing to correct
        plan = env.skill.expert_plan(env.sim, env.target_index, env.reference_index)
        expert = PlannedExpert(env.sim, plan, env.target_index, planner, seed=seed)
        info = {"is_success": False}
        while True:
            action = expert.act()
            # The commanded expert levels a tilt the policy's steps left (<= 3e-4 rad measured); the
            # demonstrations' roll and pitch are exactly 0 (std 0: normalised, any other value explodes)
            action[3:5] = 0.0
            label = frame_env_state(env.sim, spec.skill, env.target_index, env.reference_index)
            frames.append((obs["pixels"]["wrist"].copy(), obs["agent_pos"].copy(), action, label))
            obs, _, term, trunc, info = env.step(action)
            if term or trunc:
                break
        return frames, prefix, bool(info["is_success"]), env.task
    except (PlanningFailed, PhysicsError):
        return [], prefix, False, ""
    finally:
        env.close()


def replay(record: dict, actions=()) -> tuple:
    """(arm state, environment_state label, success): the record's spec rebuilt, its prefix actions
    stepped (no camera) and then `actions` (the recorded ones). Physics is deterministic, so the
    state and label are the episode's first recorded frame's."""
    from seawave_sim.datagen.env_state import frame_env_state
    from seawave_sim.env import SeaWaveEnv
    from seawave_sim.scene import EpisodeSpec

    spec = EpisodeSpec.from_dict(record["spec"])
    env = SeaWaveEnv(level=spec.level, skills=[spec.skill], variant=spec.variant, front_camera=False,
                     wrist_camera=False)
    try:
        obs, _ = env.reset(options={"episode_spec": spec})
        for action in record["takeover"]["prefix_actions"]:
            obs, *_ = env.step(action)
        state, label = obs["agent_pos"], frame_env_state(env.sim, spec.skill, env.target_index, env.reference_index)
        info = {"is_success": False}
        for action in actions:
            _, _, term, trunc, info = env.step(action)
            if term or trunc:
                break
        return state, label, bool(info["is_success"])
    finally:
        env.close()


def _shard(ckpt, out_root, repo_id, index, shard_size, seed, k_range, image_size, counter):
    import numpy as np
    from lerobot.configs.video import RGBEncoderConfig
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from seawave_sim.benchmark import policies as pol
    from seawave_sim.datagen.config import GenerateConfig
    from seawave_sim.datagen.episode import make_spec
    from seawave_sim.datagen.shards import EPISODES_FILE, ROBOT_TYPE, check_video_frames
    from seawave_sim.lerobot_env import SeaWaveEnvConfig
    from seawave_sim.planning import PlannerConfig
    from seawave_sim.scene import SpecError

    shards = Path(f"{out_root}.shards")
    final = shards / f"shard-{index:07d}"
    if final.exists():
        return
    tmp = shards / f"tmp-{index:07d}-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    cfg = GenerateConfig(repo_id=repo_id, levels=LEVELS, skills=SKILLS, image_size=image_size, wrist_camera=True,
                         seed=seed, expert_orientation="commanded")
    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task="level_1", image_size=image_size, wrist_camera=True), "cpu")
    planner = PlannerConfig(time_budget=cfg.planner_time_budget, orientation_reference=cfg.expert_orientation)
    ds = LeRobotDataset.create(repo_id=repo_id, fps=cfg.fps, features=_features(image_size), root=tmp,
                               robot_type=ROBOT_TYPE, use_videos=True, rgb_encoder=RGBEncoderConfig(vcodec=cfg.vcodec),
                               streaming_encoding=True, encoder_queue_maxsize=cfg.episode_length + 1,
                               encoder_threads=1)
    records = []
    for slot in range(index * shard_size, (index + 1) * shard_size):
        for attempt in range(cfg.max_attempts):
            try:
                spec, scene_seed = make_spec(cfg, slot, attempt)
            except SpecError:
                continue
            rng = np.random.default_rng(np.random.SeedSequence([seed, slot, attempt, 0x7A6E]))
            k = int(rng.integers(k_range[0], k_range[1] + 1))
            frames, prefix, ok, task = _episode(lp, spec, scene_seed, k, planner, image_size)
            counter.put(("kept" if ok else "failed", spec.skill))
            if not ok:
                continue
            for img, st, act, lab in frames:
                ds.add_frame({"observation.images.wrist": img, "observation.state": st, "action": act,
                              "observation.environment_state": lab, "task": task})
            ds.save_episode()
            records.append({"episode_index": len(records), "slot": slot, "attempt": attempt, "seed": scene_seed,
                            "level": spec.level, "skill": spec.skill, "target": spec.target,
                            "reference": spec.reference, "instruction": task, "instruction_id": spec.instruction_id,
                            "variant": spec.variant, "length": len(frames), "spec": spec.to_dict(),
                            "takeover": {"policy": str(ckpt), "policy_steps": k, "prefix_actions": prefix}})
            break
    ds.finalize()
    check_video_frames(tmp)
    with open(tmp / "meta" / EPISODES_FILE, "w") as f:
        f.writelines(json.dumps(r) + "\n" for r in records)
    os.replace(tmp, final)


def _worker(ckpt, out_root, repo_id, indices, shard_size, seed, k_range, image_size, counter):
    from seawave_sim.threads import configure_threads

    configure_threads(1)
    for i in indices:
        _shard(ckpt, out_root, repo_id, i, shard_size, seed, k_range, image_size, counter)


def main(argv=None) -> int:
    from tqdm import tqdm

    ckpt, out_root, repo_id, n, opts = _args(sys.argv[1:] if argv is None else argv)
    seed, workers = opts.get("seed", 11), opts.get("num_workers", 2)
    k_range = (opts.get("first_step", 4), opts.get("last_step", 24))
    shard = opts.get("shard_size", 50)  # episodes per shard: the unit of resume
    if shard < 1 or n % shard:
        raise SystemExit(f"N_EPISODES must be a multiple of --shard_size ({shard}), got {n}")
    from seawave_sim.benchmark.policies import resolve_checkpoint
    from seawave_sim.scene import SpecError

    try:
        ckpt = str(resolve_checkpoint(ckpt))
    except SpecError as e:
        raise SystemExit(f"CKPT: {e}")
    interrupted_merge = (out_root.parent / f".{out_root.name}.seawave-combine").exists()  # combine's marker
    if out_root.exists() and not interrupted_merge:
        raise SystemExit(f"{out_root} exists (a finished run): remove it to combine {out_root}.shards again")
    shards = Path(f"{out_root}.shards")
    shards.mkdir(parents=True, exist_ok=True)
    todo = [i for i in range(n // shard) if not (shards / f"shard-{i:07d}").exists()]
    done = n // shard - len(todo)
    ctx = mp.get_context("spawn")
    counter = ctx.Queue()
    procs = [ctx.Process(target=_worker, args=(ckpt, str(out_root), repo_id, todo[w::workers], shard, seed, k_range,
                                                    opts.get("image_size", 96), counter))
             for w in range(workers)]
    for p in procs:
        p.start()
    bar = tqdm(total=n, initial=done * shard, desc="takeover episodes", unit="ep")
    failed = 0
    while any(p.is_alive() for p in procs) or not counter.empty():
        try:
            kind, _ = counter.get(timeout=1.0)
        except Exception:
            continue
        if kind == "kept":
            bar.update(1)
        else:
            failed += 1
            bar.set_postfix(failed=failed)
    bar.close()
    if any(p.exitcode for p in procs):
        print("a worker failed: rerun the same command to resume", file=sys.stderr)
        return 1
    parts = sorted(shards.glob("shard-*"))
    argv = [str(out_root), repo_id]
    for p in parts:
        argv += [str(p), repo_id]
    if len(parts) == 1:
        shutil.copytree(parts[0], out_root, dirs_exist_ok=True)
        return 0
    return subprocess.call([sys.executable, "-m", "seawave_sim.reproduce.combine", *argv])


if __name__ == "__main__":
    sys.exit(main())
