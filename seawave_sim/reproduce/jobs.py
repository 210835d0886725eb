"""A tiny resumable job runner: jobs with dependencies and core counts, run two cores at a time.

Each job is a command line; it counts as done when its `done` marker exists (written only after
the command exited 0), so rerunning the pipeline skips finished jobs and reruns interrupted ones,
whose commands resume by themselves (seawave-generate and seawave-benchmark keep finished
episodes, lerobot-train continues from its last checkpoint).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Job:
    name: str
    command: list[str] | None  # None: a Python callable job (see `run`)
    cores: int = 1
    needs: tuple[str, ...] = ()
    env: dict[str, str] = field(default_factory=dict)
    run: object = None  # callable() for in-process jobs (the report)
    estimate_min: float = 0.0  # for the up-front time estimate

    def marker(self, state_dir: Path) -> Path:
        return state_dir / f"{self.name}.done"


class JobFailed(RuntimeError):
    pass


def run_jobs(jobs: list[Job], state_dir: Path, log_dir: Path, cores: int = 2, poll_s: float = 2.0) -> dict:
    """Run every job whose marker is missing, respecting `needs` and the core budget.
    Returns {job name: wall seconds} for the jobs run now."""
    state_dir.mkdir(parents=True, exist_ok=True)
    log_dir.mkdir(parents=True, exist_ok=True)
    names = {j.name for j in jobs}
    for j in jobs:
        missing = set(j.needs) - names
        if missing:
            raise ValueError(f"job {j.name} needs unknown jobs {sorted(missing)}")
    done = {j.name for j in jobs if j.marker(state_dir).exists()}
    pending = [j for j in jobs if j.name not in done]
    running: dict[str, tuple[Job, subprocess.Popen | None, float, object]] = {}
    walls: dict[str, float] = {}
    t0 = time.time()
    if done:
        print(f"[reproduce] already done: {', '.join(sorted(done))}", flush=True)
    try:
        while pending or running:
            for name, (job, proc, start, log) in list(running.items()):
                code = proc.poll()
                if code is None:
                    continue
                log.close()
                del running[name]
                if code != 0:
                    raise JobFailed(f"{name} failed with exit code {code}; see {log_dir / (name + '.log')}")
                job.marker(state_dir).write_text(f"{time.time() - start:.1f}\n")
                walls[name] = time.time() - start
                done.add(name)
                print(f"[reproduce {_clock(t0)}] done {name} in {walls[name] / 60:.1f} min", flush=True)
            free = cores - sum(j.cores for j, *_ in running.values())
            for job in list(pending):
                # ready when its inputs are done and its cores are free (or nothing else runs)
                if not set(job.needs) <= done or (job.cores > free and running):
                    continue
                pending.remove(job)
                if job.run is not None and job.command is None:  # in-process, after its inputs
                    start = time.time()
                    job.run()
                    job.marker(state_dir).write_text(f"{time.time() - start:.1f}\n")
                    walls[job.name] = time.time() - start
                    done.add(job.name)
                    continue
                log = open(log_dir / f"{job.name}.log", "a", encoding="utf-8")
                log.write(f"\n$ {' '.join(job.command)}\n")
                log.flush()
                env = {**os.environ, **job.env}
                # own process group: stopping the job also stops its data-loader / env workers
                proc = subprocess.Popen(job.command, stdout=log, stderr=subprocess.STDOUT, env=env,
                                        start_new_session=True)
                running[job.name] = (job, proc, time.time(), log)
                free -= job.cores
                print(f"[reproduce {_clock(t0)}] started {job.name} (log: {log_dir / (job.name + '.log')})",
                      flush=True)
            if pending and not running and not any(set(j.needs) <= done for j in pending):
                raise JobFailed(f"jobs can never start: {[j.name for j in pending]}")
            time.sleep(poll_s)
    except BaseException:
        for _job, proc, _start, log in running.values():
            _signal_group(proc, signal.SIGTERM)
        for _job, proc, _start, log in running.values():
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                _signal_group(proc, signal.SIGKILL)
            log.close()
        raise
    return walls


def _signal_group(proc: subprocess.Popen, sig: int) -> None:
    try:
        os.killpg(proc.pid, sig)
    except ProcessLookupError:
        pass


def _clock(t0: float) -> str:
    s = int(time.time() - t0)
    return f"{s // 3600:d}:{s % 3600 // 60:02d}:{s % 60:02d}"


def stage_argv(argv: list[str] | None, doc: str, valid) -> list[str] | int:
    """The stage helpers' shared command line: `--help` prints the module's doc (exit 0), arguments
    that `valid(argv)` rejects print it to stderr as usage (exit 2); otherwise the arguments."""
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] in (["--help"], ["-h"]):
        print(doc)
        return 0
    if not valid(argv):
        print(doc, file=sys.stderr)
        return 2
    return argv


def python_exe() -> str:
    return sys.executable
