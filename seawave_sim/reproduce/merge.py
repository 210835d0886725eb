"""Pool the per-policy benchmark runs into one and let seawave-benchmark write the joint tables.

    python -m seawave_sim.reproduce.merge <bench_dir> -- seawave-benchmark --output_dir=<bench_dir>/all ...

Every `<bench_dir>/*/episodes.jsonl` record is copied (once) into the joint run's resume log, so
the benchmark finds every episode done and only builds results.json / results.md / results.png.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from seawave_sim.reproduce.jobs import stage_argv


def main(argv: list[str] | None = None) -> int:
    argv = stage_argv(argv, __doc__, lambda a: len(a) >= 3 and a[1] == "--")
    if isinstance(argv, int):
        return argv
    bench, cmd = Path(argv[0]), argv[2:]
    out = next(Path(a.split("=", 1)[1]) for a in cmd if a.startswith("--output_dir="))
    out.mkdir(parents=True, exist_ok=True)
    log = out / "episodes.jsonl"
    seen = set(log.read_text(encoding="utf-8").splitlines()) if log.exists() else set()
    with log.open("a", encoding="utf-8") as f:
        for src in sorted(bench.glob("*/episodes.jsonl")):
            if src.parent == out:
                continue
            for line in src.read_text(encoding="utf-8").splitlines():
                if line.strip() and line not in seen:
                    f.write(line + "\n")
                    seen.add(line)
    return subprocess.run(cmd, env=os.environ).returncode


if __name__ == "__main__":
    sys.exit(main())
