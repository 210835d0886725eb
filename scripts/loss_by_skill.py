"""How well checkpoints fit each skill's demonstrations, offline (docs/EXPERIMENTS.md, series Q).

    OMP_NUM_THREADS=1 python scripts/loss_by_skill.py DATASET_ROOT CKPT [CKPT ...] [--per_skill=40] [--every=2] [--skills=a,b]
    OMP_NUM_THREADS=1 python scripts/loss_by_skill.py DATASET_ROOT CKPT [CKPT ...] --grads=N [--skills=a,b]
    OMP_NUM_THREADS=1 python scripts/loss_by_skill.py DATASET_ROOT CKPT [CKPT ...] --around_grasp [--by_step] [--skills=a,b]

For every skill in DATASET_ROOT (its `meta/seawave_episodes.jsonl` says which episode is which
skill), the first `--per_skill` episodes, every `--every`-th frame: each checkpoint's predicted
action chunk (eval mode: no dropout, no random shift) against the demonstration's, as the mean
squared error in the checkpoint's normalised action units over the chunk's real (unpadded) steps,
per action dimension. On a held-out dataset (scenes no checkpoint trained on) this is the offline
half of "does the mix cost a skill": a specialist and a mixed policy that fit a skill's held-out
actions equally well fail it in closed loop for another reason than fitting.

`--grads=N`: on N random training batches of 32 frames (of those episodes), how much of L_act's
gradient each action dimension's term carries (the norm of its gradient over every trained
parameter, over the norm of L_act's): a dimension the policy cannot predict but whose term carries
a large share is noise steering the whole network.

`--around_grasp`: the chunk's first predicted action against the demonstration's, every frame of
the episodes (of the skills whose expert closes the gripper), split at the expert's first close
command: the fraction of each dimension's variance left unexplained (1 - R^2) before the close and
after it. A policy that answers every frame after the grasp with one action (series AD: it knows the
hand has closed, not where the hand is) leaves about all of the z and yaw variance there
unexplained. `--by_step`: the median predicted / demonstrated z, yaw and gripper per step from the
close as well.
"""

from __future__ import annotations

import argparse
import collections
import json
import pathlib
import sys

import numpy as np
import torch

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from diagnose_policy import pol, training_batch, training_dataset  # noqa: E402  (threads, offline HF, EGL set there)
from policy_traces import reads_wrist  # noqa: E402

from seawave_sim.lerobot_env import SeaWaveEnvConfig  # noqa: E402

DIMS = ("x", "y", "z", "roll", "pitch", "yaw", "grip")


def skill_episodes(root: str, per_skill: int) -> dict[str, list[int]]:
    rows = [json.loads(line) for line in open(pathlib.Path(root) / "meta" / "seawave_episodes.jsonl")]
    by_skill: dict[str, list[int]] = collections.defaultdict(list)
    for r in rows:
        if len(by_skill[r["skill"]]) < per_skill:
            by_skill[r["skill"]].append(r["episode_index"])
    return dict(sorted(by_skill.items()))


def chunk_errors(ckpt: str, root: str, episodes: list[int], every: int) -> torch.Tensor:
    """(frames, 7) squared errors averaged over each frame's unpadded chunk steps."""
    from lerobot_surfer.modeling_surfer import split_previous_action

    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task="level_1", wrist_camera=reads_wrist(ckpt)), None)
    policy, pre = lp.policy, lp.processors["preprocessor"]
    ds = training_dataset(policy, root, episodes)
    keep = list(range(0, len(ds), every))
    out = []
    for start in range(0, len(keep), 32):
        batch = training_batch(ds, keep[start:start + 32], pre)
        with torch.inference_mode():
            pred = policy.predict_action_chunk(batch)
        _, actions, is_pad = split_previous_action(policy.config, batch)  # a_t.. (not a_{t-1})
        out.append(chunk_mse(pred, actions, is_pad))
    return torch.cat(out)


def chunk_mse(pred: torch.Tensor, true: torch.Tensor, is_pad: torch.Tensor) -> torch.Tensor:
    """(B, D): each frame's squared error per action dimension, averaged over the chunk steps that are
    real (LeRobot pads a chunk past the episode's end by repeating its last action: those steps say
    nothing about the fit). `pred` may be shorter than the labels (a checkpoint's chunk_size)."""
    n = pred.shape[1]
    real = ~is_pad[:, :n]
    sq = (pred - true[:, :n]) ** 2 * real[..., None]
    return sq.sum(1) / real.sum(1, keepdim=True).clamp(min=1)


def first_step_fit(ckpt: str, root: str, episodes: list[int]) -> tuple[torch.Tensor, torch.Tensor, np.ndarray]:
    """Every frame of `episodes`: the chunk's first predicted action and the demonstration's (both in
    the checkpoint's normalised units) and each frame's step from its episode's first close command;
    episodes that never close are left out."""
    from lerobot_surfer.modeling_surfer import split_previous_action

    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task="level_1", wrist_camera=reads_wrist(ckpt)), None)
    policy, pre = lp.policy, lp.processors["preprocessor"]
    ds = training_dataset(policy, root, episodes)
    grip = np.array([float(a[-1]) for a in ds.hf_dataset["action"]])
    offsets = close_offsets(np.array([int(e) for e in ds.hf_dataset["episode_index"]]), grip)
    keep = np.flatnonzero(~np.isnan(offsets))
    pred, true = [], []
    for start in range(0, len(keep), 32):
        batch = training_batch(ds, keep[start:start + 32], pre)
        with torch.inference_mode():
            pred.append(policy.predict_action_chunk(batch)[:, 0])
        true.append(split_previous_action(policy.config, batch)[1][:, 0])  # a_t, not a_{t-1}
    return torch.cat(pred), torch.cat(true), offsets[keep].astype(int)


def close_offsets(episode: np.ndarray, grip: np.ndarray) -> np.ndarray:
    """Per frame, its step relative to its episode's first close command (gripper action < 0.5):
    negative before, 0 at the command; NaN in episodes that never close."""
    out = np.full(len(grip), np.nan)
    for e in np.unique(episode):
        idx = np.flatnonzero(episode == e)
        closed = np.flatnonzero(grip[idx] < 0.5)
        if len(closed):
            out[idx] = np.arange(len(idx)) - closed[0]
    return out


def unexplained(pred: torch.Tensor, true: torch.Tensor) -> torch.Tensor:
    """Per action dimension, 1 - R^2 of pred against true (NaN where the demonstration does not vary)."""
    var = true.var(0, unbiased=False)
    mse = ((pred - true) ** 2).mean(0)
    return torch.where(var > 1e-8, mse / var.clamp(min=1e-8), torch.full_like(var, float("nan")))


def gradient_shares(ckpt: str, root: str, episodes: list[int], n_batches: int) -> torch.Tensor:
    """(n_batches, 7): the norm of the gradient of each action dimension's term of L_act (its loss
    / 7) over every trained parameter, as a fraction of the norm of L_act's gradient, on random batches of 32 frames in
    training mode (dropout, random shift), as one lerobot-train update sees them."""
    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task="level_1", wrist_camera=reads_wrist(ckpt)), None)
    policy, pre = lp.policy, lp.processors["preprocessor"]
    ds = training_dataset(policy, root, episodes)
    gen = torch.Generator().manual_seed(0)
    params = [p for p in policy.parameters() if p.requires_grad]
    cfg, shares = policy.model.config, []
    for _ in range(n_batches):
        batch = training_batch(ds, torch.randint(len(ds), (32,), generator=gen), pre)
        policy.train()
        norms = []
        for dim in [None, *range(len(DIMS))]:  # one-hot loss weights: that dimension's loss alone
            cfg.action_loss_weights = None if dim is None else [float(d == dim) for d in range(len(DIMS))]
            torch.manual_seed(1)  # the same dropout and shift for every dimension
            act, _, _ = policy.model.losses(batch, policy._training_images(batch), policy._pad_mask(batch))
            grads = torch.autograd.grad(act.mean(), params, allow_unused=True)
            norms.append(torch.sqrt(sum(g.pow(2).sum() for g in grads if g is not None)))
        shares.append(torch.stack(norms[1:]) / len(DIMS) / norms[0])  # L_act is the mean over dimensions
    return torch.stack(shares)


def around_grasp(ckpts: list[str], root: str, by_skill: dict[str, list[int]], by_step: bool) -> None:
    shown = [DIMS.index(d) for d in ("z", "yaw", "grip")]
    print("| checkpoint | skill | frames before / after the close | 1 - R^2 before: z, yaw, grip | after: z, yaw, grip |")
    print("|---|---|---|---|---|")
    for ckpt in ckpts:
        for skill, eps in by_skill.items():
            pred, true, off = first_step_fit(ckpt, root, eps)
            if not len(off):
                continue  # the expert never closes the gripper in this skill
            cells = [", ".join(f"{v:.2f}" for v in unexplained(pred[sel], true[sel])[shown].tolist())
                     for sel in (off < 0, off > 0)]
            print(f"| {ckpt} | {skill} | {int((off < 0).sum())} / {int((off > 0).sum())} | {cells[0]} | {cells[1]} |")
            if by_step:
                for k in range(-2, int(np.percentile(off, 90)) + 1):
                    p, t = pred[off == k][:, shown].median(0).values, true[off == k][:, shown].median(0).values
                    print(f"    step {k:+3d} ({int((off == k).sum())} frames): z {p[0]:+.2f} / {t[0]:+.2f}, "
                          f"yaw {p[1]:+.2f} / {t[1]:+.2f}, grip {p[2]:+.2f} / {t[2]:+.2f}  (predicted / demonstrated)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root")
    ap.add_argument("ckpts", nargs="+")
    ap.add_argument("--per_skill", type=int, default=40)
    ap.add_argument("--every", type=int, default=2)
    ap.add_argument("--skills", default="", help="comma-separated skills to keep (default: every skill in the dataset)")
    ap.add_argument("--around_grasp", action="store_true",
                    help="instead: the fit before and after the expert's first close command (z, yaw, gripper)")
    ap.add_argument("--by_step", action="store_true", help="with --around_grasp: medians per step from the close")
    ap.add_argument("--grads", type=int, default=0, metavar="N",
                    help="instead: each action dimension's share of the L_act gradient on N training batches")
    args = ap.parse_args()
    if args.by_step and not args.around_grasp:
        ap.error("--by_step goes with --around_grasp (medians per step from the close)")
    if args.grads and args.around_grasp:
        ap.error("choose one of --grads=N and --around_grasp")
    missing = [c for c in args.ckpts if not (pathlib.Path(c) / "config.json").is_file()]
    if missing:
        sys.exit(f"not a checkpoint folder (no config.json): {missing}")
    by_skill = skill_episodes(args.root, args.per_skill)
    if args.skills:
        unknown = sorted(set(args.skills.split(",")) - set(by_skill))
        if unknown:
            sys.exit(f"--skills: {unknown} not in {args.root}; it holds {sorted(by_skill)}")
        by_skill = {k: v for k, v in by_skill.items() if k in args.skills.split(",")}
    if args.grads:
        episodes = sorted(e for eps in by_skill.values() for e in eps)
        print("| checkpoint | batches | " + " | ".join(DIMS) + " |  (gradient norm of the dimension's loss / of L_act's, median)")
        print("|---|---|" + "---|" * len(DIMS))
        for ckpt in args.ckpts:
            med = gradient_shares(ckpt, args.root, episodes, args.grads).median(0).values
            print(f"| {ckpt} | {args.grads} | " + " | ".join(f"{v:.2f}" for v in med) + " |", flush=True)
        return
    if args.around_grasp:
        around_grasp(args.ckpts, args.root, by_skill, args.by_step)
        return
    print(f"{args.root}: " + ", ".join(f"{s} {len(e)}" for s, e in by_skill.items()) + f" episodes, every {args.every}th frame")
    print("| checkpoint | skill | frames | mean | " + " | ".join(DIMS) + " |")
    print("|---|---|---|---|" + "---|" * len(DIMS))
    for ckpt in args.ckpts:
        for skill, eps in by_skill.items():
            err = chunk_errors(ckpt, args.root, eps, args.every)
            per_dim = err.mean(0)
            print(f"| {ckpt} | {skill} | {len(err)} | {per_dim.mean():.3f} | "
                  + " | ".join(f"{v:.3f}" for v in per_dim) + " |", flush=True)


if __name__ == "__main__":
    main()
