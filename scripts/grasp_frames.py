"""How alike a demonstration's camera frames are around its grasp, per skill (docs/EXPERIMENTS.md, series AC).

    python scripts/grasp_frames.py DATASET_ROOT [--skills=place,move_near,pick] [--episodes=15] [--camera=wrist]

For each of the first N episodes of each skill: the frame the expert's first close command is sent
at (c), the next (c+1: the fingers have closed), the one after (c+2), and the last frame on the way
down before the open command whose TCP height is within 1 cm of frame c+1's (place: the same spot,
some 13 steps later). Mean absolute pixel differences (of 255), medians over the episodes:

- |c - c+1|: how plainly the close shows in the picture;
- |c+1 - c+2|: one step of motion, the scale to read the others on;
- |c+1 - way down|: the twin a policy that sees one frame and no state must tell apart, since the
  expert goes up from one and down from the other (demo_twins.py counts them on the arm state).

Video decoding adds its own noise (consecutive frames differ by ~3 here, by ~1 when rendered):
compare numbers within one dataset. Decodes 4 frames an episode: seconds for 15 episodes a skill.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from seawave_sim.datagen.shards import EPISODES_FILE, read_jsonl
from seawave_sim.scene import SKILLS

SAME_HEIGHT = 0.01  # m: a way-down frame this close in TCP height to the frame after the close is its twin


def grasp_frames(z: np.ndarray, grip: np.ndarray) -> tuple[int, int | None] | None:
    """One episode's TCP heights and gripper commands (1 open .. 0 closed) -> (c, way-down frame or
    None): c is the frame the first close is sent at, the way-down frame the last one after the
    highest point and up to the next open command (inclusive) within SAME_HEIGHT of frame c+1's
    height, at least 2 steps after it (None where the hand never comes back down: pick). None if the
    episode never closes the gripper."""
    closed = np.flatnonzero(grip < 0.5)
    if len(closed) == 0 or closed[0] + 2 >= len(z):
        return None
    c = int(closed[0])
    opened = np.flatnonzero(grip[c + 1:] > 0.5)
    last = c + 1 + int(opened[0]) if len(opened) else len(z) - 1
    top = c + 1 + int(np.argmax(z[c + 1:last + 1]))  # the way down starts at the highest point
    down = [i for i in range(max(c + 3, top + 1), last + 1) if abs(z[i] - z[c + 1]) < SAME_HEIGHT]
    return c, (down[-1] if down else None)


def differences(frame, c: int, down: int | None) -> dict[str, float]:
    """Mean absolute differences (of 255) between the frames around the grasp; `frame(i)` gives
    frame i as floats in [0, 1]."""
    diff = lambda a, b: float(255 * np.abs(frame(a) - frame(b)).mean())  # noqa: E731
    out = {"close": diff(c, c + 1), "next": diff(c + 1, c + 2)}
    if down is not None:
        out["way_down"] = diff(c + 1, down)
    return out


def _median(found: list[dict[str, float]], key: str) -> float | None:
    """The median of `key` over the episodes that have it (None if none has: pick's way down)."""
    values = [f[key] for f in found if key in f]
    return float(np.median(values)) if values else None


def skill_table(root: Path, skills: list[str], episodes: int, camera: str) -> dict[str, dict[str, float]]:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    meta_path = root / "meta" / EPISODES_FILE
    if not meta_path.exists():
        raise SystemExit(f"{root} is not a SeaWave LeRobotDataset (needs meta/{EPISODES_FILE}, as seawave-generate "
                         "writes it)")
    ds = LeRobotDataset(f"local/{root.name}", root=root)
    key = f"observation.images.{camera}"
    cameras = [k.rsplit(".", 1)[-1] for k in ds.meta.camera_keys]
    if key not in ds.meta.camera_keys:
        raise SystemExit(f"--camera={camera}: this dataset's cameras are {', '.join(cameras)}")
    rows = list(read_jsonl(meta_path))
    table = {}
    for skill in skills:
        found = []
        for row in [r for r in rows if r["skill"] == skill][:episodes]:
            ep = int(row["episode_index"])
            a, b = int(ds.meta.episodes["dataset_from_index"][ep]), int(ds.meta.episodes["dataset_to_index"][ep])
            items = ds.hf_dataset.select(range(a, b))
            z = np.array([s[2] for s in items["observation.state"]], float)
            grip = np.array([act[6] for act in items["action"]], float)
            at = grasp_frames(z, grip)
            if at is not None:
                found.append(differences(lambda i: ds[a + i][key].numpy(), *at))
        table[skill] = {"episodes": len(found), "way_down_found": sum("way_down" in f for f in found),
                        **{k: _median(found, k) for k in ("close", "next", "way_down")}}
    return table


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("root", type=Path, help="a LeRobotDataset folder written by seawave-generate")
    parser.add_argument("--skills", default="place,move_near,pick", help=f"comma-separated, of {', '.join(SKILLS)}")
    parser.add_argument("--episodes", type=int, default=15, help="the first N episodes of each skill")
    parser.add_argument("--camera", default="wrist")
    args = parser.parse_args(argv)
    skills = [s.strip() for s in args.skills.split(",") if s.strip()]
    bad = [s for s in skills if s not in SKILLS]
    if bad or not skills:
        parser.error(f"--skills: {', '.join(bad) or 'none given'}; the skills are {', '.join(SKILLS)}")
    if args.episodes < 1:
        parser.error(f"--episodes must be >= 1, got {args.episodes}")
    table = skill_table(args.root, skills, args.episodes, args.camera)
    fmt = lambda v: "-" if v is None else f"{v:.1f}"  # noqa: E731
    print("| skill | episodes (with a way-down twin) | close: c vs c+1 | next: c+1 vs c+2 | "
          "way down: c+1 vs its twin |")
    print("|---|---|---|---|---|")
    for skill, r in table.items():
        print(f"| {skill} | {r['episodes']} ({r['way_down_found']}) | {fmt(r['close'])} | {fmt(r['next'])} | "
              f"{fmt(r['way_down'])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
