"""A hand-camera-only copy of a SeaWave dataset, made with LeRobot's own `lerobot-edit-dataset`.

    python -m seawave_sim.reproduce.hand_only <src_root> <src_repo_id> <dst_root> <dst_repo_id>

Why: a policy that reads only the hand camera still pays for decoding the front camera's video
when the dataset holds it; the copy trains 0.80x as long per update (BENCHMARKS.md, "Training
loop"), and the hand camera alone is the best-measured CPU recipe (docs/EXPERIMENTS.md, series H
and S). The tool keeps the episodes, their order and the statistics of the remaining features,
but not our per-episode records (skill, scene spec, outcome), which are copied over.

An interrupted copy is removed and made again (the copy takes about a minute for 4000 episodes).
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

from seawave_sim.reproduce.jobs import stage_argv

DROP = "observation.images.front"
RECORDS = "meta/seawave_episodes.jsonl"  # not seawave_generation.json: the copy is not a run to resume


def main(argv: list[str] | None = None) -> int:
    argv = stage_argv(argv, __doc__, lambda a: len(a) == 4)
    if isinstance(argv, int):
        return argv
    src, src_id, dst, dst_id = Path(argv[0]), argv[1], Path(argv[2]), argv[3]
    if not (src / "meta" / "info.json").is_file():
        print(f"hand_only: {src} is not a LeRobot dataset (no meta/info.json)", file=sys.stderr)
        return 2
    if dst.exists():  # an interrupted copy: the tool refuses an existing folder
        shutil.rmtree(dst)
    tool = Path(sys.executable).with_name("lerobot-edit-dataset")
    cmd = [str(tool), f"--repo_id={src_id}", f"--root={src}", f"--new_repo_id={dst_id}", f"--new_root={dst}",
           "--operation.type=remove_feature", f"--operation.feature_names=[\"{DROP}\"]"]
    code = subprocess.run(cmd).returncode
    if code != 0:
        return code
    if (src / RECORDS).is_file():
        shutil.copy(src / RECORDS, dst / RECORDS)
    return 0


if __name__ == "__main__":
    sys.exit(main())
