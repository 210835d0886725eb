"""Env throughput on one core: env.step with one camera, physics alone, rendering alone, reset.

    MUJOCO_GL=egl python benchmarks/bench_env.py [--image_size 224] [--repeats 5] [--output F]

Prints medians over repeats (this machine is noisy) and writes outputs/bench_env.json (or
--output; `make bench` records benchmarks/env_results.json).
"""

import argparse
import json
import os
import statistics
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from seawave_sim.env import SeaWaveEnv  # noqa: E402
from seawave_sim.policies import ScriptedExpert  # noqa: E402


def bench(image_size: int, steps: int) -> dict:
    env = SeaWaveEnv(level=2, skills=["pick"], image_size=image_size, episode_length=10_000)
    env.reset(seed=0)
    expert = ScriptedExpert(env)
    t0 = time.perf_counter()
    for _ in range(steps):
        env.step(expert.act())
    step_s = (time.perf_counter() - t0) / steps
    sim = env.sim
    n = 2000
    t0 = time.perf_counter()
    mujoco.mj_step(sim.model, sim.data, nstep=n)
    sub_s = (time.perf_counter() - t0) / n
    t0 = time.perf_counter()
    for _ in range(200):
        sim.render("front", image_size, image_size)
    render_s = (time.perf_counter() - t0) / 200
    t0 = time.perf_counter()
    for _ in range(200):
        sim.controller.apply(np.zeros(7))
    ik_s = (time.perf_counter() - t0) / 200
    t0 = time.perf_counter()
    for k in range(1, 6):  # a new scene each: compile, settle, first frame (renderer set-up included)
        env.reset(seed=k)
    reset_s = (time.perf_counter() - t0) / 5
    env.close()
    return {
        "env_steps_per_s": 1 / step_s,
        "physics_substeps_per_s": 1 / sub_s,
        "substeps_per_env_step": sim.n_substeps,
        "render_frames_per_s": 1 / render_s,
        "ik_solves_per_s": 1 / ik_s,
        "reset_ms": 1e3 * reset_s,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--image_size", type=int, default=224)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--output", default="outputs/bench_env.json", help="results JSON (default: %(default)s)")
    args = ap.parse_args()
    import torch  # noqa: F401  (pin one thread like a worker process would)

    torch.set_num_threads(1)
    runs = [bench(args.image_size, args.steps) for _ in range(args.repeats)]
    med = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
    for k, v in med.items():
        print(f"{k:>26}: {v:10.1f}")
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"image_size": args.image_size, "repeats": args.repeats, "median": med}, indent=2))


if __name__ == "__main__":
    main()
