"""Reuse finished benchmark episodes: copy records into a run's resume log, then run seawave-benchmark.

    python -m seawave_sim.reproduce.merge <bench_dir> -- seawave-benchmark --output_dir=<bench_dir>/all ...
    python -m seawave_sim.reproduce.merge <bench_dir>/builtins --policies=blind -- seawave-benchmark --output_dir=<run> ...

The records come from `<dir>/episodes.jsonl`, or from every `<dir>/*/episodes.jsonl` when `<dir>`
is a folder of runs; `--policies=a,b` keeps only those policies' records. Each is copied (once)
into the target run's resume log, so the benchmark finds those episodes done: pooling every run
only builds results.json / results.md / results.png, and a checkpoint's run reuses the blind
floor that the built-ins' run measured on the same episodes instead of rolling it out again.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from seawave_sim.reproduce.jobs import stage_argv


def _valid(argv: list[str]) -> bool:
    if "--" not in argv:
        return False
    head, cmd = argv[: argv.index("--")], argv[argv.index("--") + 1:]
    flags = [a for a in head[1:] if a.startswith("--policies=")]
    return len(head) in (1, 2) and len(head) - 1 == len(flags) and bool(cmd)


def copy_records(src: Path, log: Path, policies: set[str] | None = None) -> int:
    """Append src's records (of `policies`, or all) that `log` lacks; returns how many were added."""
    sources = [src / "episodes.jsonl"] if (src / "episodes.jsonl").is_file() else sorted(src.glob("*/episodes.jsonl"))
    seen = set(log.read_text(encoding="utf-8").splitlines()) if log.exists() else set()
    added = 0
    with log.open("a", encoding="utf-8") as f:
        for path in sources:
            if path.resolve() == log.resolve():
                continue
            for line in path.read_text(encoding="utf-8").splitlines():
                if not line.strip() or line in seen:
                    continue
                if policies is not None and json.loads(line).get("policy") not in policies:
                    continue
                f.write(line + "\n")
                seen.add(line)
                added += 1
    return added


def main(argv: list[str] | None = None) -> int:
    argv = stage_argv(argv, __doc__, _valid)
    if isinstance(argv, int):
        return argv
    head, cmd = argv[: argv.index("--")], argv[argv.index("--") + 1:]
    policies = {p for a in head[1:] for p in a.split("=", 1)[1].split(",") if p} if len(head) > 1 else None
    outs = [a.split("=", 1)[1] for a in cmd if a.startswith("--output_dir=")]
    if not outs:
        print("merge: the seawave-benchmark command needs --output_dir=", file=sys.stderr)
        return 2
    out = Path(outs[0])
    out.mkdir(parents=True, exist_ok=True)
    added = copy_records(Path(head[0]), out / "episodes.jsonl", policies)
    # 0 on a rerun (already copied) or when the source holds none: then the benchmark rolls them out
    print(f"merge: {added} episode records of {', '.join(sorted(policies)) if policies else 'every policy'} copied "
          f"from {head[0]} into {out / 'episodes.jsonl'}", file=sys.stderr)
    return subprocess.run(cmd, env=os.environ).returncode


if __name__ == "__main__":
    sys.exit(main())
