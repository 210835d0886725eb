"""Can an image encoder learn *where* the target is from this many scenes? (docs/EXPERIMENTS.md, series D)

    OMP_NUM_THREADS=1 python scripts/probe_localization.py DATASET_ROOT [--train_episodes=170]
        [--coordinates] [--shift=4] [--pool=flatten|mean] [--steps=1200]

Trains Surfer's own image path (ConvBackbone -> TokenLearner, optionally with keypoint coordinates
and random-shift augmentation) plus a small MLP to regress the target's table (x, y) from single
frames, on a level-1 single-object dataset (pick): frames before the grasp, where the target has not
moved from its spec position. Reports the mean position error (cm) on training scenes and on the
last 30 episodes' scenes, which are never trained on. A policy cannot reach better than its encoder
can localise; a large train/test gap means it memorises scenes instead.
"""

import argparse
import glob
import json
import time
from pathlib import Path

import av
import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import torch
from torch import nn

from lerobot_surfer.augment import random_shift
from lerobot_surfer.encoders import ConvBackbone
from lerobot_surfer.token_learner import TokenLearner, grid_side

CPU_PRESET = Path(__file__).resolve().parents[1] / "configs" / "surfer_cpu.json"
HELD_OUT = 30
BEFORE_GRASP = 14  # frames 0..13: the expert is still approaching, the target is where the spec put it


def load(root: Path) -> tuple[torch.Tensor, np.ndarray, np.ndarray]:
    """uint8 frames (N, 3, H, W), target (x, y) per frame, episode index per frame."""
    rows = pd.concat([pq.read_table(f).to_pandas() for f in sorted(glob.glob(f"{root}/data/*/*.parquet"))])
    videos = sorted(glob.glob(f"{root}/videos/*/*/*.mp4"))
    frames = np.stack([f.to_ndarray(format="rgb24") for v in videos for f in av.open(v).decode(video=0)])
    if len(frames) != len(rows):
        raise ValueError(f"{root}: {len(frames)} video frames for {len(rows)} rows (one camera expected)")
    target = {}
    for line in open(root / "meta" / "seawave_episodes.jsonl"):
        rec = json.loads(line)
        objects = {o["name"]: o for o in rec["spec"]["scene"]["objects"]}
        obj = objects[rec["target"]]
        target[rec["episode_index"]] = (obj["x"], obj["y"])
    ep = rows.episode_index.to_numpy()
    keep = rows.frame_index.to_numpy() < BEFORE_GRASP
    xy = np.array([target[e] for e in ep], dtype=np.float32)
    return torch.from_numpy(frames[keep]).permute(0, 3, 1, 2), xy[keep], ep[keep]


class Localiser(nn.Module):
    def __init__(self, image_size: int, coordinates: bool, pool: str = "flatten", n_tokens: int = 8):
        super().__init__()
        self.pool = pool
        channels = json.loads(CPU_PRESET.read_text())["policy"]["cnn_channels"]  # the encoder Surfer-CPU trains
        self.backbone = ConvBackbone(tuple(channels), image_size, position_embedding=False)
        side = grid_side(self.backbone.n_patches) if coordinates else None
        self.token_learner = TokenLearner(self.backbone.out_dim, n_tokens, 64, side)
        width = self.backbone.out_dim * (n_tokens if pool == "flatten" else 1)
        self.head = nn.Sequential(nn.Linear(width, 256), nn.GELU(), nn.Linear(256, 2))

    def forward(self, images: torch.Tensor) -> torch.Tensor:
        tokens = self.token_learner(self.backbone(images))
        # "mean": tokens averaged before the head, as Surfer's action head pools its decoder output
        return self.head(tokens.flatten(1) if self.pool == "flatten" else tokens.mean(1))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("root", type=Path)
    ap.add_argument("--train_episodes", type=int, default=170)
    ap.add_argument("--coordinates", action="store_true")
    ap.add_argument("--shift", type=int, default=0)
    ap.add_argument("--steps", type=int, default=1200)
    ap.add_argument("--pool", choices=("flatten", "mean"), default="flatten")
    ap.add_argument("--batch_size", type=int, default=64)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)

    images, xy, ep = load(args.root)
    n_eps = ep.max() + 1
    train = np.where(ep < min(args.train_episodes, n_eps - HELD_OUT))[0]
    test = np.where(ep >= n_eps - HELD_OUT)[0]
    mean, std = xy[train].mean(0), xy[train].std(0)
    target = torch.from_numpy((xy - mean) / std)
    net = Localiser(images.shape[-1], args.coordinates, args.pool)
    opt = torch.optim.AdamW(net.parameters(), 3e-4, weight_decay=1e-4)

    def error_cm(idx: np.ndarray) -> float:
        net.eval()
        with torch.no_grad():
            out = torch.cat([net(images[idx[i:i + 256]].float() / 255) for i in range(0, len(idx), 256)])
        net.train()
        return float(np.linalg.norm(out.numpy() * std + mean - xy[idx], axis=1).mean() * 100)

    start = time.time()
    print(f"{len(train)} training frames from {min(args.train_episodes, n_eps - HELD_OUT)} scenes, "
          f"{len(test)} test frames from {HELD_OUT}; predicting the mean: {np.linalg.norm(xy[test] - mean, axis=1).mean() * 100:.2f} cm")
    for step in range(1, args.steps + 1):
        batch = rng.choice(train, args.batch_size)
        x = random_shift(images[batch].float() / 255, args.shift)
        loss = (net(x) - target[batch]).pow(2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        if step % (args.steps // 4) == 0:
            print(f"step {step}: train {error_cm(train[::5]):.2f} cm, held-out scenes {error_cm(test):.2f} cm "
                  f"({time.time() - start:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
