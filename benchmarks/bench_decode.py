"""Video decoding speed of LeRobot's two backends (torchcodec, PyAV) on a SeaWave dataset.

    MUJOCO_GL=egl python benchmarks/bench_decode.py --episodes 8 --image_size 96 --repeats 5

Generates a small dataset with seawave-generate into a temporary folder (or reads --root), then
times (wall clock, and CPU time of the process with all its threads: steadier on a shared
machine), per backend, (a) training-style random access: `ds[i]` at random frames with the
frame window (t-2, t-1, t, t+1) of surfer_cpu before series F and (b) decoding every frame of every episode
in order. Prints medians over repeats and writes outputs/bench_decode.json (or --output).
Also checks that both backends return the same pixels.
"""

import argparse
import json
import os
import random
import statistics
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("SVT_LOG", "1")

KEY = "observation.images.front"
WINDOW = [-0.2, -0.1, 0.0, 0.1]  # n_obs_steps=3 plus the next frame at 10 fps (surfer_cpu before series F)


def make_dataset(root: Path, episodes: int, image_size: int) -> None:
    from seawave_sim.datagen.config import GenerateConfig
    from seawave_sim.datagen.generate import generate

    generate(GenerateConfig(repo_id="local/bench_decode", root=str(root), num_episodes=episodes, levels=[1, 2],
                            skills=["pick", "push_front", "knock_over"], image_size=image_size, progress=False))


def random_access(root: Path, backend: str, n: int, seed: int) -> float:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/bench_decode", root=root, video_backend=backend, delta_timestamps={KEY: WINDOW})
    idx = random.Random(seed).sample(range(ds.num_frames), min(n, ds.num_frames))
    t0, c0 = time.perf_counter(), time.process_time()
    for i in idx:
        ds[i]
    frames = len(idx) * len(WINDOW)
    return frames / (time.perf_counter() - t0), 1000 * (time.process_time() - c0) / frames


def sequential(root: Path, backend: str) -> tuple[float, list]:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from lerobot.datasets.video_utils import decode_video_frames

    ds = LeRobotDataset("local/bench_decode", root=root, video_backend=backend)
    frames, n, t, cpu = [], 0, 0.0, 0.0
    for ep in range(ds.num_episodes):
        meta = ds.meta.episodes[ep]
        length = meta["length"]
        start = meta[f"videos/{KEY}/from_timestamp"]
        ts = [start + k / ds.fps for k in range(length)]
        path = ds.root / ds.meta.get_video_file_path(ep, KEY)
        t0, c0 = time.perf_counter(), time.process_time()
        out = decode_video_frames(path, ts, ds.tolerance_s, backend)
        t, cpu = t + time.perf_counter() - t0, cpu + time.process_time() - c0
        n += length
        frames.append(out[::10])
    return n / t, 1000 * cpu / n, frames


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", help="an existing seawave-generate dataset (default: generate one)")
    ap.add_argument("--episodes", type=int, default=8)
    ap.add_argument("--image_size", type=int, default=96)
    ap.add_argument("--samples", type=int, default=200, help="random-access samples per repeat")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--output", default="outputs/bench_decode.json")
    args = ap.parse_args()
    import torch

    torch.set_num_threads(1)
    from seawave_sim.video_decoder import announce

    backends = ["pyav"] + (["torchcodec"] if announce("bench_decode") == "torchcodec" else [])
    with tempfile.TemporaryDirectory(prefix="bench_decode_") as tmp:
        root = Path(args.root) if args.root else Path(tmp) / "ds"
        if not args.root:
            make_dataset(root, args.episodes, args.image_size)
        keys = ("random_frames_per_s", "random_cpu_ms_per_frame", "sequential_frames_per_s",
                "sequential_cpu_ms_per_frame")
        runs = {b: {k: [] for k in keys} for b in backends}
        pixels = {}
        for r in range(args.repeats):  # interleaved, so machine noise hits both alike
            for b in backends:
                fps, ms = random_access(root, b, args.samples, seed=r)
                runs[b]["random_frames_per_s"].append(fps)
                runs[b]["random_cpu_ms_per_frame"].append(ms)
                fps, ms, pixels[b] = sequential(root, b)
                runs[b]["sequential_frames_per_s"].append(fps)
                runs[b]["sequential_cpu_ms_per_frame"].append(ms)
    same = None
    if len(backends) == 2:
        same = max(float((a - b).abs().max()) for a, b in zip(pixels["pyav"], pixels["torchcodec"]))
    med = {b: {k: statistics.median(v) for k, v in m.items()} for b, m in runs.items()}
    for b, m in med.items():
        print(f"{b:>11}: random access {m['random_frames_per_s']:7.1f} frames/s "
              f"({m['random_cpu_ms_per_frame']:.3f} CPU ms/frame), sequential {m['sequential_frames_per_s']:7.1f} "
              f"frames/s ({m['sequential_cpu_ms_per_frame']:.3f} CPU ms/frame)")
    if same is not None:
        print(f"max pixel difference between the backends: {same}")
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"args": vars(args), "median": med, "runs": runs, "max_pixel_diff": same,
                               "load": os.getloadavg()}, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
