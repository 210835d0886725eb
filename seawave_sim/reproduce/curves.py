"""Learning curves: losses from the training log, success from every saved checkpoint.

    python -m seawave_sim.reproduce.curves <train_output_dir> <curve_dir> <image_size> <episodes_per_level>

Success vs step runs seawave-benchmark on the first `episodes_per_level` protocol episodes of each
level for every numbered checkpoint (the same episodes for all of them); the full protocol of the
last checkpoint is the main benchmark's job.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from seawave_sim.reproduce.jobs import stage_argv

LOG_LINE = re.compile(r"step:(\d+[KMB]?)\b.*")
RESUMED = re.compile(r"resuming from step (\d+)")  # seawave_sim.reproduce.train_or_resume
BAR_STEP = re.compile(r"\|\s*(\d+)/\d+ \[")  # tqdm's exact count, printed just before the log line
NUM = {"K": 1e3, "M": 1e6, "B": 1e9}


def checkpoints(train_dir: Path) -> list[Path]:
    return sorted((p for p in (train_dir / "checkpoints").iterdir() if p.name.isdigit()), key=lambda p: int(p.name))


def parse_losses(log_text: str, keys=("loss", "loss_act", "loss_scene")) -> dict[str, list[tuple[int, float]]]:
    """(step, value) per key from lerobot-train's periodic log lines ("step:200 ... loss_act:0.41 ...").
    A resumed run logs again from its checkpoint: later lines for a step replace earlier ones. LeRobot
    rounds the logged step from 1000 on ("step:2K" for 2000-2999), so the progress bar's count on the
    same terminal line is used where there is one."""
    out: dict[str, dict[int, float]] = {k: {} for k in keys}
    offset = 0  # a resumed run's bar counts from its checkpoint (train_or_resume logs which one)
    for line in log_text.replace("\r", "\n").splitlines():
        resumed = RESUMED.search(line)
        if resumed or line.startswith("$ "):  # "$ <command>": the runner starts a (re)run
            offset = int(resumed.group(1)) if resumed else 0
            continue
        m = LOG_LINE.search(line)
        if not m:
            continue
        tok, bar = m.group(1), BAR_STEP.search(line[: m.start()])
        step = offset + int(bar.group(1)) if bar else int(float(tok[:-1]) * NUM[tok[-1]]) if tok[-1] in NUM else int(tok)
        for k in keys:
            v = re.search(rf"\b{k}:([-0-9.e+]+)", line)
            if v:
                out[k][step] = float(v.group(1))
    return {k: sorted(v.items()) for k, v in out.items() if v}


def main(argv: list[str] | None = None) -> int:
    argv = stage_argv(argv, __doc__, lambda a: len(a) == 4)
    if isinstance(argv, int):
        return argv
    train_dir, curve_dir, image_size, n = Path(argv[0]), Path(argv[1]), int(argv[2]), int(argv[3])
    ckpts = checkpoints(train_dir)
    if not ckpts:
        print(f"curves: no numbered checkpoints in {train_dir / 'checkpoints'}", file=sys.stderr)
        return 2
    cmd = [str(Path(sys.executable).with_name("seawave-benchmark")),
           "--policies=[" + ",".join(str(c) for c in ckpts) + "]", f"--output_dir={curve_dir}",
           "--tasks=[all_levels]", f"--n_episodes={n}", f"--image_size={image_size}",
           "--batch_size=2", "--use_async_envs=false", "--chart=false"]
    return subprocess.run(cmd, env=os.environ).returncode


if __name__ == "__main__":
    sys.exit(main())
