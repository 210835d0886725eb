"""`seawave-benchmark`: the paper's evaluation protocol for any set of policies.

    seawave-benchmark --policies='[expert]' --tasks='[level_1]' --n_episodes=20 --output_dir=/tmp/seawave_bench
    seawave-benchmark --policies='[expert,blind,random,outputs/train/act/checkpoints/last]'   # the full protocol
    seawave-benchmark --policy.path=outputs/train/surfer --policy.path=outputs/train/act --tasks='[all_levels]'
    seawave-benchmark --backend=ray --ray_address=auto   # one Ray task per episode, on a running cluster

Default: levels 1-4 at 95 episodes each, then the three robustness scenarios at 120 each, with a
balanced skill mix (protocol.protocol_skill). The `blind` floor (seawave_sim/blind.py: it reads
only agent_pos) joins every run unless --floor=false. Writes results.json (every episode),
results.md (tables), results.png (bar chart) and episodes.jsonl (the resume log: rerunning the
same command skips episodes already finished by the same policy fingerprint). Every flag is
checked before the first episode runs.
"""

from __future__ import annotations

import json
import logging
import os
import sys
import time
from collections import Counter
from dataclasses import asdict
from pathlib import Path

import draccus

from seawave_sim.benchmark import policies as pol
from seawave_sim.benchmark import protocol as proto
from seawave_sim.benchmark.config import DEFAULT_TASKS, BenchmarkConfig  # noqa: F401  (re-exported)
from seawave_sim.benchmark.report import bar_chart, build_results, markdown
from seawave_sim.benchmark.runner import EpisodePool, run_task
from seawave_sim.ray_cluster import RAY_MISSING, ray_installed
from seawave_sim.scene import SKILLS, SpecError, check_choice
from seawave_sim.threads import configure_threads

def _argv(argv: list[str]) -> list[str]:
    """Fold LeRobot-style `--policy.path=X` (repeatable) into --policies."""
    paths = [a.split("=", 1)[1] for a in argv if a.startswith("--policy.path=")]
    rest = [a for a in argv if not a.startswith("--policy.path=")]
    if paths:
        given = [a for a in rest if a.startswith("--policies=")]
        if given:
            rest.remove(given[0])
            paths = [s.strip() for s in given[0].split("=", 1)[1].strip("[]").split(",") if s.strip()] + paths
        rest.append("--policies=[" + ",".join(paths) + "]")
    return rest


def prepare(cfg: BenchmarkConfig) -> tuple[list[str], list[str], dict]:
    """Check every flag and build every task's episodes; raises SpecError before anything runs."""
    specs_file = None
    if cfg.episode_specs:
        if not Path(cfg.episode_specs).is_file():
            raise SpecError(f"--episode_specs: no such file {cfg.episode_specs!r}")
        from seawave_sim.instructions.library import load_episode_specs  # lazy: separate module

        specs_file = load_episode_specs(cfg.episode_specs)
        if not specs_file:
            raise SpecError(f"--episode_specs: {cfg.episode_specs} holds no episodes")
        specs_file = proto.complete_file_specs(specs_file, cfg.protocol_seed, cfg.object_set, cfg.image_size)
    tasks = proto.expand_tasks(cfg.tasks or (proto.tasks_in_specs(specs_file) if specs_file else DEFAULT_TASKS))
    specs = list(cfg.policies or ["expert", "blind", "random"])
    if cfg.floor and "blind" not in specs:
        specs.append("blind")
    labels = pol.check_policies(specs)
    cameras = {s: pol.camera_inputs(s) for s in specs}
    unknown = {s: c for s, c in cameras.items() if set(c) - {"front", "wrist"}}
    if unknown:
        raise SpecError(f"policies read cameras SeaWave does not have (it has front and wrist): {unknown}")
    for name in ("front", "wrist"):  # render what some policy reads, and only that (the built-ins read none)
        readers = [s for s, c in cameras.items() if name in c]
        flag = f"{name}_camera"
        if getattr(cfg, flag) is False and readers:
            raise SpecError(f"--{flag}=false, but {readers} read observation.images.{name}; drop the flag "
                            "(it defaults to on for such checkpoints)")
        if getattr(cfg, flag) is None:
            setattr(cfg, flag, bool(readers))  # recorded in results.json
    for s in cfg.skills or ():
        check_choice("skill", s, SKILLS)
    if cfg.n_episodes is not None and cfg.n_episodes < 1:
        raise SpecError(f"--n_episodes must be >= 1, got {cfg.n_episodes}")
    if cfg.batch_size < 1:
        raise SpecError(f"--batch_size must be >= 1, got {cfg.batch_size}")
    if not (16 <= cfg.image_size <= 1024) or cfg.episode_length < 1:
        raise SpecError("--image_size must be in 16..1024 and --episode_length >= 1")
    check_choice("backend", cfg.backend, ("local", "ray"))
    if cfg.backend == "ray" and not ray_installed():
        raise SpecError(RAY_MISSING)
    if cfg.ray_gpus_per_task < 0:
        raise SpecError(f"--ray_gpus_per_task must be >= 0, got {cfg.ray_gpus_per_task}")
    if cfg.instructions and not Path(cfg.instructions).is_file():
        raise SpecError(f"--instructions: no such file {cfg.instructions!r}")
    from seawave_sim.scene_gen import load_default_library

    library = load_default_library(cfg.instructions)  # the shipped library unless given
    episodes = {}
    for t in tasks:
        if specs_file:
            eps = proto.specs_for_task(specs_file, t)[: cfg.n_episodes]
            if not eps:
                raise SpecError(f"--episode_specs holds no {t} episodes (tasks in it: "
                                f"{', '.join(proto.tasks_in_specs(specs_file))})")
        else:
            eps = proto.protocol_episodes(t, cfg.n_episodes or proto.PAPER_EPISODES[t],
                                          protocol_seed=cfg.protocol_seed, skills=cfg.skills,
                                          object_set=cfg.object_set, image_size=cfg.image_size, library=library)
        episodes[t] = eps
    return list(zip(specs, labels)), tasks, episodes


def run(cfg: BenchmarkConfig) -> dict:
    plan, tasks, episodes = prepare(cfg)
    out = Path(cfg.output_dir)
    out.mkdir(parents=True, exist_ok=True)
    from seawave_sim.lerobot_env import SeaWaveEnvConfig

    env_cfg = SeaWaveEnvConfig(task=tasks[0], image_size=cfg.image_size, episode_length=cfg.episode_length,
                               skills=cfg.skills, object_set=cfg.object_set, wrist_camera=cfg.wrist_camera,
                               front_camera=cfg.front_camera)
    env_kwargs = dict(image_size=cfg.image_size, episode_length=cfg.episode_length, object_set=cfg.object_set,
                      instruction_library=cfg.instructions, wrist_camera=cfg.wrist_camera,
                      front_camera=cfg.front_camera)
    records_path = out / "episodes.jsonl"
    all_eps: dict[str, dict[str, list[dict]]] = {}
    t0 = time.time()

    def progress(label, task, k, n):
        print(f"[{time.time() - t0:7.1f}s] {label} {task}: {k}/{n} episodes", flush=True)

    n_envs = min(cfg.batch_size, max(len(e) for e in episodes.values()))  # no idle sub-envs
    if cfg.backend == "ray":
        from seawave_sim.benchmark import ray_backend

        pool = ray_backend.RayPool(episodes, env_kwargs, cfg.protocol_seed, env_cfg, cfg.ray_address,
                                   cfg.batch_size, cfg.ray_gpus_per_task, cfg.device)
        runner = ray_backend.run_task
    else:
        pool = EpisodePool(episodes, n_envs, cfg.use_async_envs, env_kwargs, cfg.protocol_seed)
        runner = run_task
    try:
        fingerprints = {}
        for spec, label in plan:
            lp = pol.load_policy(spec, env_cfg, cfg.device, label=label)
            fingerprints[label] = lp.fingerprint
            all_eps[label] = {t: runner(lp, t, pool, records_path, progress) for t in tasks}
    finally:
        pool.close()
    skill_mix = {t: dict(sorted(Counter(f"level_{e.level}/{e.skill}" if t in proto.VARIANT_TASKS else e.skill
                                        for e in eps).items())) for t, eps in episodes.items()}
    protocol = {"protocol_seed": cfg.protocol_seed, "tasks": tasks,
                "n_episodes": {t: len(e) for t, e in episodes.items()}, "skill_mix": skill_mix,
                "policies": {label: spec for spec, label in plan}, "fingerprints": fingerprints, "config": asdict(cfg),
                "episode_specs": cfg.episode_specs, "instructions": f"test split of {cfg.instructions or 'the shipped data/instructions.jsonl'}"}
    results = build_results(all_eps, protocol)
    (out / "results.json").write_text(json.dumps(results, indent=1, sort_keys=True), encoding="utf-8")
    md = markdown(results)
    (out / "results.md").write_text(md, encoding="utf-8")
    if cfg.chart:
        bar_chart(results, out / "results.png")
    print(md)
    print(f"wrote {out / 'results.json'}, results.md" + (", results.png" if cfg.chart else ""))
    return results


def main(argv: list[str] | None = None) -> int:
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    os.environ.setdefault("MUJOCO_GL", "egl")
    configure_threads()  # one torch thread unless SEAWAVE_TORCH_THREADS says otherwise
    if not sys.stderr.isatty():  # rollout()'s per-step tqdm bar floods logs; it only honours SLURM
        import lerobot.scripts.lerobot_eval as le

        le.inside_slurm = lambda: True
    argv = _argv(sys.argv[1:] if argv is None else list(argv))
    try:
        cfg = draccus.parse(config_class=BenchmarkConfig, args=argv)
    except SystemExit as e:
        return 0 if e.code in (0, None) else 2  # --help exits 0; a parse error 2
    try:
        run(cfg)
    except SpecError as e:
        print(f"seawave-benchmark: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
