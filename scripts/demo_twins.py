"""How often a demonstration asks for opposite actions in the same arm state, per skill.

    python scripts/demo_twins.py DATASET_ROOT [--position_cm=1.0] [--opening_mm=5.0] [--min_dz_mm=3.0]
        [--same_previous_action] [--history_stride=S] [--json=OUT]

A policy that sees one frame and no history (`n_obs_steps=1`) maps one input to one action. Where
an expert's path goes back through a state it already passed with the opposite action (place:
up to 8 cm, then down again over the same spot; the gripper closing on the object, then opening
at the same height after setting it down), the demonstrations contradict each other for such a
policy, whatever it sees: the hand camera shows the same picture both times. This counts, in
each episode of a SeaWave LeRobotDataset, the frames that have a *twin* in the same episode,
not among its two neighbours on either side: a frame with the TCP within `--position_cm`, the
gripper opening within `--opening_mm`, and either a z command of the other sign (both at least
`--min_dz_mm` a step) or the other gripper command (open against closed). Reads the parquet
files only (no video), a few seconds for 2000 episodes. `--same_previous_action` counts only the
twins whose previous command is the same as the frame's (its z direction: up, down or still, and
its gripper command): what stays contradictory for a policy given a_{t-1}
(`--policy.previous_action_input`). `--history_stride=S` counts only the twins whose frame S steps
earlier (the episode's first frame before it starts, as LeRobot pads) is also in the same state as
the frame's own: what stays contradictory for a policy that also sees frame t-S
(`--policy.n_obs_steps=2 --policy.history_stride=S`), the arm state standing in for the picture.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
import pandas as pd

from seawave_sim.datagen.shards import EPISODES_FILE, read_jsonl


def episode_twins(state: np.ndarray, action: np.ndarray, position: float, opening: float,
                  min_dz: float, same_previous: bool = False, history: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Per frame: (has a z twin, has a gripper twin). state (T, 7): TCP xyz, rpy, opening (m);
    action (T, 7): TCP deltas, rotation deltas, gripper command (0 closed .. 1 open)."""
    n = len(state)
    z_twin, grip_twin = np.zeros(n, bool), np.zeros(n, bool)
    moving = np.abs(action[:, 2]) >= min_dz
    # the previous command's class: z up / down / still, gripper open / closed; none at the first frame
    prev_z = np.r_[2, (np.sign(action[:-1, 2]) * (np.abs(action[:-1, 2]) >= min_dz))]
    prev_grip = np.r_[2, action[:-1, 6] > 0.5]
    back = state[np.maximum(np.arange(n) - history, 0)]  # frame t-history, padded with the first
    for i in range(n):
        same = (np.linalg.norm(state[:, :3] - state[i, :3], axis=1) < position) \
            & (np.abs(state[:, 6] - state[i, 6]) < opening)
        if same_previous:
            same &= (prev_z == prev_z[i]) & (prev_grip == prev_grip[i])
        if history:
            same &= (np.linalg.norm(back[:, :3] - back[i, :3], axis=1) < position) \
                & (np.abs(back[:, 6] - back[i, 6]) < opening)
        same[max(0, i - 2): i + 3] = False  # its neighbours differ by one step of motion, not by phase
        z_twin[i] = moving[i] and np.any(same & moving & (np.sign(action[:, 2]) != np.sign(action[i, 2])))
        grip_twin[i] = np.any(same & (np.abs(action[:, 6] - action[i, 6]) > 0.5))
    return z_twin, grip_twin


def skill_table(root: Path, position: float, opening: float, min_dz: float,
                same_previous: bool = False, history: int = 0) -> dict[str, dict[str, int]]:
    files = sorted(root.glob("data/*/*.parquet"))
    meta_path = root / "meta" / EPISODES_FILE
    if not files or not meta_path.exists():
        raise SystemExit(f"{root} is not a SeaWave LeRobotDataset (needs data/*/*.parquet and "
                         f"meta/{EPISODES_FILE}, as seawave-generate writes them)")
    skills = {int(row["episode_index"]): row["skill"] for row in read_jsonl(meta_path)}
    df = pd.concat([pd.read_parquet(f, columns=["observation.state", "action", "episode_index"]) for f in files])
    states, actions = np.stack(df["observation.state"].values), np.stack(df["action"].values)
    episodes = df["episode_index"].to_numpy()
    table: dict[str, dict[str, int]] = defaultdict(lambda: dict(frames=0, z=0, gripper=0, either=0, episodes=0,
                                                                episodes_with=0))
    for ep in np.unique(episodes):
        m = episodes == ep
        z, g = episode_twins(states[m], actions[m], position, opening, min_dz, same_previous, history)
        row = table[skills[int(ep)]]
        row["frames"] += int(m.sum())
        row["z"] += int(z.sum())
        row["gripper"] += int(g.sum())
        row["either"] += int((z | g).sum())
        row["episodes"] += 1
        row["episodes_with"] += int((z | g).any())
    return dict(sorted(table.items()))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("root", type=Path, help="a LeRobotDataset folder written by seawave-generate")
    parser.add_argument("--position_cm", type=float, default=1.0)
    parser.add_argument("--opening_mm", type=float, default=5.0)
    parser.add_argument("--min_dz_mm", type=float, default=3.0)
    parser.add_argument("--same_previous_action", action="store_true",
                        help="a twin must also follow the same previous command (z direction, gripper)")
    parser.add_argument("--history_stride", type=int, default=0,
                        help="a twin's frame this many steps earlier must also be in the same state (0: not asked)")
    parser.add_argument("--json", type=Path, default=None, help="also write the table here")
    args = parser.parse_args(argv)
    if args.history_stride < 0:
        parser.error(f"--history_stride must be >= 0 (0: no history frame), got {args.history_stride}")
    table = skill_table(args.root, args.position_cm / 100, args.opening_mm / 1000, args.min_dz_mm / 1000,
                        args.same_previous_action, args.history_stride)
    print("| skill | frames | with a z twin | with a gripper twin | either | episodes with one |")
    print("|---|---|---|---|---|---|")
    for skill, r in table.items():
        pct = lambda k: f"{r[k]} ({100 * r[k] / max(r['frames'], 1):.1f} %)"  # noqa: E731
        print(f"| {skill} | {r['frames']} | {pct('z')} | {pct('gripper')} | {pct('either')} | "
              f"{r['episodes_with']}/{r['episodes']} |")
    if args.json:
        args.json.write_text(json.dumps(table, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
