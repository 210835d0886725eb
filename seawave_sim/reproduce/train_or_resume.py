"""Run one `lerobot-train` to completion across interruptions.

    python -m seawave_sim.reproduce.train_or_resume <output_dir> -- lerobot-train <flags...>

Finished (the last checkpoint is at --steps): nothing to do. A checkpoint exists: resume from it
with LeRobot's own `--resume=true` (optimizer, scheduler and step restored). Interrupted before the
first checkpoint: start again (lerobot-train refuses to reuse a non-empty output folder).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

from seawave_sim.reproduce.jobs import stage_argv


def checkpoint_step(out: Path) -> int | None:
    f = out / "checkpoints" / "last" / "training_state" / "training_step.json"
    if not f.is_file():
        return None
    return int(json.loads(f.read_text())["step"])


def wanted_steps(cmd: list[str]) -> int:
    for a in cmd:
        if a.startswith("--steps="):
            return int(a.split("=", 1)[1])
    raise SystemExit("train_or_resume: the lerobot-train command must give --steps")


def main(argv: list[str] | None = None) -> int:
    argv = stage_argv(argv, __doc__, lambda a: len(a) >= 3 and a[1] == "--")
    if isinstance(argv, int):
        return argv
    out, cmd = Path(argv[0]), argv[2:]
    steps, have = wanted_steps(cmd), checkpoint_step(out)
    if have is not None and have >= steps:
        print(f"{out}: finished at step {have}", flush=True)
        return 0
    if have is not None:
        config = out / "checkpoints" / "last" / "pretrained_model" / "train_config.json"
        print(f"{out}: resuming from step {have}", flush=True)
        cmd = [cmd[0], "--resume=true", f"--config_path={config}"]
    elif out.exists():
        print(f"{out}: interrupted before its first checkpoint; starting again", flush=True)
        shutil.rmtree(out)
    return subprocess.run(cmd, env=os.environ).returncode


if __name__ == "__main__":
    sys.exit(main())
