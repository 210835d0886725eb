"""The reproduction's stages as jobs: generate -> train 5 models -> evaluate 8 policies -> report.

    make reproduce                       # = python -m seawave_sim.reproduce.pipeline --publish_dir=docs
    python -m seawave_sim.reproduce.pipeline --output_dir=outputs/reproduce --episodes=4000 --steps=8000 \
        --eval_episodes=0                # a longer run: more data and steps, the full protocol

The defaults took 2.0 hours on a 2-core machine: 2000 demonstrations of levels 1-4 from the
commanded-orientation expert (series S), a hand-camera-only copy of them that every model trains on
(the best-measured CPU recipe: series H and S, 0.80x the update time), 4000 steps per Surfer model
and 1200 for ACT (27-36 minutes of training each, two at a time: its ResNet-18 costs 3x per step),
the first 32 protocol episodes of every level and robustness scenario (the same episodes for every
policy; `--eval_episodes=0` runs the paper's full 95 per level and 120 per scenario, about 740 per
policy, which adds about half an hour here: a checkpoint runs 60-75 episodes a minute beside
another job, and the blind floor is rolled out once, in the built-ins' run). `--cameras=both` trains
on both cameras instead (the 2026-12-12 run's setting).

Everything runs on this machine's CPU, two jobs at a time (one core each: a training run is one
torch thread plus a data-loader worker; an evaluation is one process stepping its envs in turn), so
that a 2-core machine is always busy and never oversubscribed (oversubscribed torch thrashes, see
seawave_sim/threads.py). Rerun the same command after an interruption: finished jobs are skipped and
interrupted ones continue where they stopped.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from seawave_sim.reproduce.jobs import Job, JobFailed, run_jobs

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
THREADS = {"OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "SEAWAVE_TORCH_THREADS": "1",
           "MUJOCO_GL": "egl", "HF_HUB_OFFLINE": "1", "HF_DATASETS_OFFLINE": "1", "WANDB_MODE": "disabled",
           "TOKENIZERS_PARALLELISM": "false"}

# The five trained models: Surfer, its three ablations (paper section "Ablation Studies"), and
# LeRobot's ACT, all on the same data, steps and batch size.
SURFER = ["--config_path=configs/surfer_cpu.json"]
MODELS: dict[str, list[str]] = {
    "surfer": SURFER,
    "surfer_no_sp": SURFER + ["--policy.use_scene_prediction=false"],
    "surfer_concat": SURFER + ["--policy.fusion=concat"],
    "surfer_text_sp": SURFER + ["--policy.scene_condition=instruction"],
    "act": ["--config_path=configs/act_cpu.json"],
}
# Seconds per update at batch 32 on the hand-only copy, one thread, beside another job (measured in
# the 2026-12-18 run, docs/EXPERIMENTS.md series T): the up-front estimate, and longest first in the
# queue. ACT's ResNet-18 costs 3x Surfer's small CNN; scene prediction 1.3x (the t+1 frame's pass).
SECONDS_PER_UPDATE = {"surfer": 0.52, "surfer_no_sp": 0.40, "surfer_concat": 0.51, "surfer_text_sp": 0.54,
                      "act": 1.57}
CAMERAS = ("wrist", "both")
EXPERT_ORIENTATIONS = ("commanded", "measured")  # seawave-generate --expert_orientation
# one checkpoint in one process stepping two envs beside another job: 59-76 (ACT 44) in the 2026-12-18
# run, mostly 100-step failures (its bench logs; the blind floor is reused, not counted)
EVAL_EPISODES_PER_MIN = 60
CURVE_MODELS = ("surfer", "act")  # success vs step from their intermediate checkpoints
BUILTINS = ("expert", "blind", "random")


@dataclass
class ReproConfig:
    output_dir: str = "outputs/reproduce"
    publish_dir: str | None = None  # where RESULTS.md and its figures go (make reproduce: docs)
    episodes: int = 2000  # demonstrations, levels 1-4
    image_size: int = 96
    wrist_camera: bool = True  # also record the hand camera: the CPU recipe needs it
    cameras: str = "wrist"  # what the models train on: "wrist" (a hand-only copy) or "both" (every camera recorded)
    expert_orientation: str = "commanded"  # the expert's rotation commands carry no tracking corrections
    steps: int = 4000
    act_steps: int = 1200  # ACT's budget in about the same training time (4000 steps would take 3x)
    batch_size: int = 32
    checkpoints: int = 3  # saved per run; the learning curve evaluates each
    curve_episodes: int = 8  # per level, for the success-vs-step curve
    eval_episodes: int = 32  # per level and scenario (a prefix of the protocol); 0 = the paper's 95 / 120
    seed: int = 0
    models: tuple[str, ...] = tuple(MODELS)

    @property
    def out(self) -> Path:
        return Path(self.output_dir).resolve()

    @property
    def hand_only(self) -> bool:
        """The models train on a hand-camera-only copy of the generated dataset."""
        return self.cameras == "wrist"

    @property
    def train_data(self) -> tuple[str, Path]:
        """(repo id, root) of the dataset every model trains on."""
        if self.hand_only:
            return "local/seawave_reproduce_wrist", self.out / "dataset_wrist"
        return "local/seawave_reproduce", self.out / "dataset"


def steps_of(cfg: ReproConfig, name: str) -> int:
    return cfg.act_steps if name == "act" else cfg.steps


def _train_job(cfg: ReproConfig, name: str) -> Job:
    out = cfg.out / "train" / name
    steps = steps_of(cfg, name)
    save_freq = max(1, -(-steps // cfg.checkpoints))  # rounded up: exactly --checkpoints of them, the last at --steps
    repo_id, root = cfg.train_data
    fresh = [str(BIN / "lerobot-train"), *MODELS[name], f"--dataset.repo_id={repo_id}",
             f"--dataset.root={root}", f"--output_dir={out}", f"--job_name={name}",
             f"--steps={steps}", f"--batch_size={cfg.batch_size}", f"--save_freq={save_freq}",
             "--log_freq=50", "--num_workers=1", "--policy.push_to_hub=false", "--wandb.enable=false",
             f"--seed={1000 + cfg.seed}"]
    cmd = [sys.executable, "-m", "seawave_sim.reproduce.train_or_resume", str(out), "--", *fresh]
    return Job(f"train_{name}", cmd, cores=1, needs=(_data_job(cfg),), env=THREADS,
               estimate_min=steps * SECONDS_PER_UPDATE[name] / 60)


def _data_job(cfg: ReproConfig) -> str:
    return "hand_only" if cfg.hand_only else "generate"


def _bench_cmd(cfg: ReproConfig, policies: list[str], out: Path) -> list[str]:
    """The full protocol (or its first --eval_episodes per task), one process stepping two envs."""
    cmd = [str(BIN / "seawave-benchmark"), f"--policies=[{','.join(policies)}]", f"--output_dir={out}",
           f"--image_size={cfg.image_size}", "--batch_size=2", "--use_async_envs=false"]
    if cfg.eval_episodes:  # 0: the full protocol
        cmd.append(f"--n_episodes={cfg.eval_episodes}")
    return cmd


def _eval_min(cfg: ReproConfig, policies: int = 1, per_task: int | None = None, tasks: int = 7) -> float:
    n = per_task or cfg.eval_episodes or 105  # the full protocol: 740 episodes over 7 tasks
    return policies * n * tasks / EVAL_EPISODES_PER_MIN


def build_jobs(cfg: ReproConfig) -> list[Job]:
    """Training runs first, longest first, then the evaluations: the two cores stay busy to the end."""
    out = cfg.out
    jobs = [Job("generate", [str(BIN / "seawave-generate"), "--repo_id=local/seawave_reproduce",
                             f"--root={out / 'dataset'}", f"--num_episodes={cfg.episodes}", "--levels=[1,2,3,4]",
                             f"--image_size={cfg.image_size}", "--num_workers=2", f"--seed={cfg.seed}",
                             f"--wrist_camera={str(cfg.wrist_camera).lower()}",
                             f"--expert_orientation={cfg.expert_orientation}"],
                cores=2, env=THREADS, estimate_min=cfg.episodes / 110)]
    if cfg.hand_only:
        repo_id, root = cfg.train_data
        jobs.append(Job("hand_only", [sys.executable, "-m", "seawave_sim.reproduce.hand_only", str(out / "dataset"),
                                      "local/seawave_reproduce", str(root), repo_id],
                        needs=("generate",), env=THREADS, estimate_min=cfg.episodes / 4000))
    order = sorted(cfg.models, key=lambda m: -SECONDS_PER_UPDATE[m])
    jobs += [_train_job(cfg, name) for name in order]
    jobs.append(Job("bench_builtins", _bench_cmd(cfg, list(BUILTINS), out / "bench" / "builtins"),
                    env=THREADS, estimate_min=_eval_min(cfg, policies=3)))
    for name in order:
        ckpt = out / "train" / name
        # the blind floor joins every table: its episodes come from the built-ins' run, not a rerun
        reuse = [sys.executable, "-m", "seawave_sim.reproduce.merge", str(out / "bench" / "builtins"),
                 "--policies=blind", "--"]
        jobs.append(Job(f"bench_{name}", reuse + _bench_cmd(cfg, [str(ckpt)], out / "bench" / name),
                        needs=(f"train_{name}", "bench_builtins"), env=THREADS, estimate_min=_eval_min(cfg)))
        if name in CURVE_MODELS:
            jobs.append(Job(f"curve_{name}", [sys.executable, "-m", "seawave_sim.reproduce.curves", str(ckpt),
                                              str(out / "curves" / name), str(cfg.image_size),
                                              str(cfg.curve_episodes)],
                            needs=(f"train_{name}",), env=THREADS,
                            estimate_min=_eval_min(cfg, cfg.checkpoints, cfg.curve_episodes, tasks=4)))
    merged = [f"bench_{n}" for n in cfg.models] + ["bench_builtins"]
    policies = list(BUILTINS) + [str(out / "train" / n) for n in cfg.models]
    jobs.append(Job("bench_merge", [sys.executable, "-m", "seawave_sim.reproduce.merge", str(out / "bench"),
                                    "--", *_bench_cmd(cfg, policies, out / "bench" / "all")],
                    needs=tuple(merged), env=THREADS, estimate_min=1))
    return jobs


def estimate_minutes(jobs: list[Job], cores: int = 2) -> float:
    """Critical-path-free estimate: total core-minutes over the cores (the runner keeps both busy)."""
    return sum(j.estimate_min * j.cores for j in jobs) / cores


NOT_RESULTS = ("output_dir", "publish_dir")  # where things go, not what they are


def settings_clash(cfg: ReproConfig) -> str | None:
    """Finished stages are skipped by their markers, so a rerun into a folder made with other
    settings would mix two runs' results: say which settings differ instead."""
    saved = cfg.out / "reproduce_config.json"
    if not saved.is_file():
        return None
    old = json.loads(saved.read_text())
    new = json.loads(json.dumps(asdict(cfg)))
    differ = [f"--{k}: {old.get(k, '(not recorded)')!r} there, {v!r} now" for k, v in new.items()
              if k not in NOT_RESULTS and old.get(k) != v]
    if not differ:
        return None
    return (f"{cfg.out} holds a run made with other settings ({'; '.join(differ)}). Rerun with its settings "
            "to continue it, or give another --output_dir (or remove that folder) for a new run")


def _flag(text: str) -> bool:
    if text.lower() not in ("true", "false", "1", "0"):
        raise argparse.ArgumentTypeError(f"expected true or false, got {text!r}")
    return text.lower() in ("true", "1")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    for f, default in asdict(ReproConfig()).items():
        kind = type(default) if default is not None and not isinstance(default, tuple) else str
        kind = _flag if isinstance(default, bool) else kind
        ap.add_argument(f"--{f}", type=kind, default=default)
    args = vars(ap.parse_args(argv))
    if isinstance(args["models"], str):
        args["models"] = tuple(m for m in args["models"].strip("[]").split(",") if m)
    cfg = ReproConfig(**args)
    unknown = set(cfg.models) - set(MODELS)
    if unknown:
        print(f"reproduce: unknown models {sorted(unknown)}; valid: {', '.join(MODELS)}", file=sys.stderr)
        return 2
    for name, value, valid in (("cameras", cfg.cameras, CAMERAS),
                               ("expert_orientation", cfg.expert_orientation, EXPERT_ORIENTATIONS)):
        if value not in valid:
            print(f"reproduce: --{name}={value!r} is not one of {', '.join(valid)}", file=sys.stderr)
            return 2
    if cfg.cameras == "wrist" and not cfg.wrist_camera:
        print("reproduce: --cameras=wrist trains on the hand camera, so it needs --wrist_camera=true "
              "(or use --cameras=both)", file=sys.stderr)
        return 2
    if (cfg.episodes < 8 or min(cfg.steps, cfg.act_steps) < cfg.checkpoints or cfg.image_size < 16
            or cfg.eval_episodes < 0):
        print("reproduce: need --episodes >= 8, --steps and --act_steps >= --checkpoints, --image_size >= 16 and "
              "--eval_episodes >= 0 (0 = the full protocol)", file=sys.stderr)
        return 2
    for config in ("configs/surfer_cpu.json", "configs/act_cpu.json"):
        if not (REPO / config).is_file():
            print(f"reproduce: {config} is missing (run from a checkout of the repository)", file=sys.stderr)
            return 2
    clash = settings_clash(cfg)
    if clash:
        print(f"reproduce: {clash}", file=sys.stderr)
        return 2
    jobs = build_jobs(cfg)
    cfg.out.mkdir(parents=True, exist_ok=True)
    (cfg.out / "reproduce_config.json").write_text(json.dumps(asdict(cfg), indent=1))
    print(f"[reproduce] {len(jobs)} jobs, about {estimate_minutes(jobs) / 60:.1f} h on 2 cores "
          f"(estimate from this project's measured rates); outputs in {cfg.out}", flush=True)
    t0 = time.time()
    try:
        walls = run_jobs(jobs, cfg.out / "state", cfg.out / "logs")
    except JobFailed as e:
        print(f"reproduce: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("\nreproduce: interrupted; rerun the same command to continue", file=sys.stderr)
        return 130
    finally:  # wall time over all invocations (an interrupted run's time counts too)
        elapsed = cfg.out / "state" / "elapsed_s"
        total = float(elapsed.read_text()) if elapsed.exists() else 0.0
        elapsed.write_text(f"{total + time.time() - t0:.1f}\n")
    from seawave_sim.reproduce.report import write_report

    walls["_total_s"] = float((cfg.out / "state" / "elapsed_s").read_text())
    path = write_report(cfg, walls)
    print(f"[reproduce] report: {path}")
    if cfg.publish_dir:
        pub = Path(cfg.publish_dir)
        pub.mkdir(parents=True, exist_ok=True)
        shutil.copy(path, pub / "RESULTS.md")
        shutil.copytree(path.parent / "results", pub / "results", dirs_exist_ok=True)
        print(f"[reproduce] published {pub / 'RESULTS.md'} and {pub / 'results'}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
