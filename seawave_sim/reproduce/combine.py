"""One training dataset from several SeaWave datasets, made with LeRobot's own `lerobot-edit-dataset`.

    python -m seawave_sim.reproduce.combine <dst_root> <dst_repo_id> <src_root> <src_repo_id> [<src_root> <src_repo_id> ...]

Why: to add demonstrations of some skills to an existing dataset without regenerating it (e.g. a
second `seawave-generate --skills='[pick,place]' --seed=1` run beside a first run of every skill).
LeRobot's merge checks that the sources agree (fps, robot type, features: a hand-only copy does
not merge with a dataset that still holds the front camera, nor a labelled one with an unlabelled
one), keeps the episodes in the order given and aggregates the statistics; our per-episode
records (skill, scene spec, outcome) are concatenated after it, renumbered to the merged episode
indices, so `env_state`, `replay` and the diagnostics read the result as any generated dataset.
A source whose videos lost frames (`python -m seawave_sim.datagen.check_videos`) is refused.

The sources' video and data files are kept as they are (`concatenate_*=false`): the merge is then
a copy, not a re-encode. An interrupted merge is removed and made again; any other existing
output folder is refused.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

from seawave_sim.datagen.check_videos import video_faults
from seawave_sim.datagen.shards import EPISODES_FILE, read_jsonl
from seawave_sim.reproduce.jobs import stage_argv


def _valid(argv: list[str]) -> bool:
    return len(argv) >= 6 and len(argv) % 2 == 0


def _check_source(root: Path) -> str | None:
    """Why `root` cannot be merged, or None."""
    info = root / "meta" / "info.json"
    if not info.is_file():
        return f"{root} is not a LeRobot dataset (no meta/info.json)"
    if not (root / "meta" / EPISODES_FILE).is_file():
        return f"{root} is not a SeaWave dataset (no meta/{EPISODES_FILE})"
    n = json.loads(info.read_text())["total_episodes"]
    m = len(read_jsonl(root / "meta" / EPISODES_FILE))
    if n != m:
        return f"{root} holds {n} episodes but {m} records in meta/{EPISODES_FILE}"
    faults = video_faults(root)
    if faults:  # merged, they would pair images with the wrong actions in the result too
        return f"{root} has videos that lost frames: " + "; ".join(f.describe() for f in faults)
    return None


def main(argv: list[str] | None = None) -> int:
    argv = stage_argv(argv, __doc__, _valid)
    if isinstance(argv, int):
        return argv
    dst, dst_id = Path(argv[0]), argv[1]
    sources = [(Path(argv[i]), argv[i + 1]) for i in range(2, len(argv), 2)]
    for root, _ in sources:
        if root.resolve() == dst.resolve():
            print(f"combine: the output {dst} is also a source", file=sys.stderr)
            return 2
        why = _check_source(root)
        if why:
            print(f"combine: {why}", file=sys.stderr)
            return 2
    marker = dst.parent / f".{dst.name}.seawave-combine"  # there while a merge into dst runs
    if dst.exists() and not marker.exists():
        print(f"combine: {dst} exists and is not an interrupted merge: remove it or choose another folder",
              file=sys.stderr)
        return 2
    if dst.exists():  # an interrupted merge: LeRobot's tool refuses an existing folder
        shutil.rmtree(dst)
    dst.parent.mkdir(parents=True, exist_ok=True)
    marker.touch()
    tool = Path(sys.executable).with_name("lerobot-edit-dataset")
    cmd = [str(tool), f"--new_repo_id={dst_id}", f"--new_root={dst}", "--operation.type=merge",
           f"--operation.repo_ids={json.dumps([s for _, s in sources])}",
           f"--operation.roots={json.dumps([str(r) for r, _ in sources])}",
           "--operation.concatenate_videos=false", "--operation.concatenate_data=false"]
    code = subprocess.run(cmd).returncode
    if code != 0:
        return code
    records = [r for root, _ in sources for r in read_jsonl(root / "meta" / EPISODES_FILE)]
    for i, r in enumerate(records):  # LeRobot keeps the sources' order: the indices follow it
        r["episode_index"] = i
    n = json.loads((dst / "meta" / "info.json").read_text())["total_episodes"]
    if n != len(records):
        print(f"combine: the merge holds {n} episodes but the sources {len(records)} records", file=sys.stderr)
        return 1
    tmp = dst / "meta" / f".{EPISODES_FILE}.tmp"
    tmp.write_text("".join(json.dumps(r) + "\n" for r in records))
    tmp.replace(dst / "meta" / EPISODES_FILE)
    marker.unlink()
    return 0


if __name__ == "__main__":
    sys.exit(main())
