"""Whole-loop `lerobot-train` speed by thread count, data-loader workers and OpenMP wait policy.

    MUJOCO_GL=egl .venv/bin/python benchmarks/bench_train.py --root data/l1 --steps 300 \
        --configs t1w2,t2w2,t2w2p,t2w1p

`benchmarks/bench_policy.py` times an update on a batch already in memory; this times what a
user waits for: `lerobot-train` itself (data loading, video decoding, forward, backward, AdamW),
with the series-G recipe's flags (hand camera, no scene prediction) unless `--extra` says
otherwise. A configuration `tNwM[p]` runs torch with N intra-op threads (OMP_NUM_THREADS=N),
M data-loader workers, and with `p` `OMP_WAIT_POLICY=PASSIVE`, so that libgomp's idle threads
sleep instead of spin-waiting (the thrash that made one thread our default on 2 cores).

`--sample_cost=N` first times N random `LeRobotDataset[i]` reads in this process (what every
data-loader worker does per sample: the parquet rows of the action chunk and the video frames of
every camera of the dataset), with the delta timestamps the recipe's policy asks for and with the
one-frame observation window it asked for before, on `--root` or on each of `--sample_roots` (e.g.
the dataset and a hand-camera-only copy of it); the update alone is `updt_s` in the table.

Reported per configuration: seconds per update between the first and the last logged step (the
start-up and the first `--log_freq` steps, where the workers fill their queues, are left out), the
projected wall time of 10 000 updates, and the machine's load average before the run, because
these machines are shared. Nothing is saved: `--save_checkpoint=false`, a temporary output folder.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

CONFIG = re.compile(r"^t(\d+)w(\d+)(p?)$")
STEP_LINE = re.compile(r"INFO (\d{4}-\d\d-\d\d \d\d:\d\d:\d\d) .*?step:(\S+) .*?updt_s:([\d.]+) data_s:([\d.]+)")
G_RECIPE = ["--policy.use_scene_prediction=false", '--policy.cameras=["wrist"]']


def parse_config(text: str) -> tuple[int, int, bool]:
    m = CONFIG.match(text)
    if not m or int(m.group(1)) < 1:
        raise SystemExit(f"bad configuration {text!r}: expected tNwM or tNwMp (N >= 1 torch threads, M data-loader "
                         "workers, p = OMP_WAIT_POLICY=PASSIVE), e.g. t1w2,t2w1p")
    return int(m.group(1)), int(m.group(2)), bool(m.group(3))


def one_run(root: str, steps: int, log_freq: int, threads: int, workers: int, passive: bool,
            extra: list[str]) -> dict:
    lerobot_train = shutil.which("lerobot-train", path=str(Path(sys.executable).parent)) or "lerobot-train"
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), SEAWAVE_TORCH_THREADS=str(threads), MKL_NUM_THREADS=str(threads),
               HF_HUB_OFFLINE="1", TOKENIZERS_PARALLELISM="false")
    env.pop("OMP_WAIT_POLICY", None)
    if passive:
        env["OMP_WAIT_POLICY"] = "PASSIVE"
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [lerobot_train, "--config_path=configs/surfer_cpu.json", f"--dataset.repo_id=local/{Path(root).name}",
               f"--dataset.root={root}", f"--output_dir={tmp}/run", "--job_name=bench_train", f"--steps={steps}",
               f"--log_freq={log_freq}", "--save_checkpoint=false", "--policy.push_to_hub=false",
               f"--num_workers={workers}", *G_RECIPE, *extra]
        proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"lerobot-train failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
    # LeRobot logs 'step:2K' for every step from 2000 to 2999: only exact step numbers (< 1000) time anything
    rows = [(dt.datetime.fromisoformat(t), int(s), float(u), float(d))
            for t, s, u, d in STEP_LINE.findall(proc.stderr + proc.stdout) if s.isdigit()]
    if len(rows) < 2:
        raise SystemExit(f"fewer than two exactly logged steps: --steps must exceed 2 x --log_freq ({log_freq}), "
                         "and only steps below 1000 are logged exactly")
    (t0, s0, *_), (t1, s1, *_) = rows[0], rows[-1]
    per_update = (t1 - t0).total_seconds() / (s1 - s0)
    return {"threads": threads, "workers": workers, "passive": passive, "load_before": round(load, 2),
            "s_per_update": round(per_update, 3), "min_per_10k": round(per_update * 10_000 / 60, 1),
            "updt_s_last": rows[-1][2], "data_s_last": rows[-1][3], "steps_timed": s1 - s0}


def sample_costs(roots: list[str], n: int, repeats: int = 5) -> list[dict]:
    """ms per `LeRobotDataset.__getitem__` (one thread, n random frames, median of `repeats` interleaved
    passes) for each dataset, read as the recipe's policy asks (its own row plus the action chunk) and,
    for comparison, through the one-frame observation window ([0]) that Surfer asked for before it
    read the row."""
    import random
    import statistics
    import time

    import torch
    from lerobot.datasets.factory import resolve_delta_timestamps
    from lerobot.datasets.lerobot_dataset import LeRobotDataset, LeRobotDatasetMetadata

    from lerobot_surfer.configuration_surfer import SurferConfig

    torch.set_num_threads(1)
    preset = json.loads(Path("configs/surfer_cpu.json").read_text())["policy"]
    cfg = SurferConfig(n_obs_steps=preset["n_obs_steps"], chunk_size=preset["chunk_size"],
                       n_action_steps=preset["n_action_steps"], use_scene_prediction=False, cameras=["wrist"])
    reads = []
    for root in roots:
        meta = LeRobotDatasetMetadata(f"local/{Path(root).name}", root=root)
        asked = resolve_delta_timestamps(cfg, meta)
        window = dict(asked, **{k: [0.0] for k in meta.features if k.startswith("observation.")})
        for how, deltas in (("row", asked), ("[0] window", window)):
            ds = LeRobotDataset(f"local/{Path(root).name}", root=root, delta_timestamps=deltas)
            reads.append({"root": root, "cameras": meta.video_keys, "read": how, "ds": ds, "ms": []})
    rng = random.Random(0)
    frames = [rng.randrange(min(len(r["ds"]) for r in reads)) for _ in range(n)]
    for r in reads:
        r["ds"][frames[0]]  # opens the files and decoders
    for _ in range(repeats):
        for r in reads:
            t0 = time.perf_counter()
            for i in frames:
                r["ds"][i]
            r["ms"].append((time.perf_counter() - t0) / n * 1000)
    return [{"root": r["root"], "cameras": r["cameras"], "read": r["read"],
             "ms_per_sample": round(statistics.median(r["ms"]), 1)} for r in reads]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", required=True, help="a LeRobotDataset folder (seawave-generate --root=...)")
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--log_freq", type=int, default=50)
    ap.add_argument("--configs", default="t1w2,t2w2,t2w2p,t2w1p,t1w1")
    ap.add_argument("--extra", default="", help="more lerobot-train flags, space-separated")
    ap.add_argument("--json", default=None, help="append the rows here as JSON lines too")
    ap.add_argument("--sample_cost", type=int, default=0, help="first time this many dataset reads in this process")
    ap.add_argument("--sample_roots", default="", help="comma-separated datasets for --sample_cost (default: --root)")
    a = ap.parse_args()
    configs = [parse_config(c) for c in a.configs.split(",") if c]  # every name checked before any run; "" = none
    if not (Path(a.root) / "meta" / "info.json").exists():
        raise SystemExit(f"--root={a.root} is not a LeRobotDataset folder (no meta/info.json)")
    if a.sample_cost:
        rows = sample_costs(a.sample_roots.split(",") if a.sample_roots else [a.root], a.sample_cost)
        print("| dataset | cameras decoded | read | ms per sample | vs the first row |\n|---|---|---|---|---|")
        for r in rows:
            print(f"| {Path(r['root']).name} | {', '.join(r['cameras'])} | {r['read']} | {r['ms_per_sample']} "
                  f"| {r['ms_per_sample'] / rows[0]['ms_per_sample']:.2f} |", flush=True)
    if not configs:
        return
    print("| torch threads | workers | OMP_WAIT_POLICY | load before | s / update | min per 10 000 | updt_s | data_s |")
    print("|---|---|---|---|---|---|---|---|")
    for threads, workers, passive in configs:
        r = one_run(a.root, a.steps, a.log_freq, threads, workers, passive, a.extra.split())
        print(f"| {threads} | {workers} | {'PASSIVE' if passive else 'default'} | {r['load_before']} | {r['s_per_update']} "
              f"| {r['min_per_10k']} | {r['updt_s_last']} | {r['data_s_last']} |", flush=True)
        if a.json:
            with open(a.json, "a") as f:
                f.write(json.dumps(r) + "\n")


if __name__ == "__main__":
    main()
