"""The generation driver: resume bookkeeping, workers, progress, merge, Hub push."""

from __future__ import annotations

import json
import math
import os
import shutil
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict
from pathlib import Path

from seawave_sim.datagen.config import ConfigError, GenerateConfig
from seawave_sim.datagen.merge import merge_into, read_summary, recover, work_dir_for
from seawave_sim.datagen.shards import (
    SHARD_FILE,
    clean_partial,
    committed_shards,
    generate_shard,
)

CONFIG_FILE = "config.json"


class Progress:
    """tqdm bar over kept episodes, with failures in the postfix (tqdm supplies the ETA)."""

    def __init__(self, total: int, initial: int, enabled: bool):
        from tqdm import tqdm

        self.bar = tqdm(total=total, initial=initial, unit="ep", desc="kept", disable=not enabled, dynamic_ncols=True)
        self.failed = 0

    def __call__(self, kind: str, skill: str, reason: str) -> None:
        if kind == "kept":
            self.bar.update(1)
        else:
            self.failed += 1
            self.bar.set_postfix(failed=self.failed, last=f"{skill}:{reason}")

    def close(self):
        self.bar.close()


LEGACY_IDENTITY = {"wrist_camera": False, "expert_orientation": "measured", "expert_noise": 0.0}


def _state(root: Path, work: Path, identity: dict):
    """(covered slots, kept so far) from the output dataset and the committed shards; refuses to
    resume with settings that would change the episodes."""
    from seawave_sim.scene_gen import LEGACY_LAYOUT, layout_version
    from seawave_sim.skills.base import LEGACY_EXPERT

    prev = read_summary(root)
    saved = json.loads((work / CONFIG_FILE).read_text()) if (work / CONFIG_FILE).exists() else None
    for other in (prev and prev["identity"], saved):
        if other:  # datasets made before a key existed were made with its default
            other = {**LEGACY_IDENTITY, "layout": layout_version(other.get("levels", [1]), LEGACY_LAYOUT),
                     "expert": LEGACY_EXPERT, **other}
        if other and other != identity:
            diff = {k: (other.get(k), identity[k]) for k in identity if other.get(k) != identity[k]}
            if "layout" in diff:
                hint = ("the scene generator lays levels 2-4 out differently since these episodes were made "
                        "(seawave_sim/scene_gen.py LAYOUT_VERSION): generate into another --root")
            elif "expert" in diff:
                hint = ("the experts demonstrate differently since these episodes were made "
                        "(seawave_sim/skills/base.py EXPERT_VERSION): generate into another --root")
            else:
                hint = "use the same flags to resume, or another --root"
            raise ConfigError(f"{root} was generated with different settings {diff} (old, new); {hint}")
    covered, skipped = set(), set()
    if prev:
        covered |= set(prev["covered_slots"])
        skipped |= set(prev["skipped_slots"])
    for s in committed_shards(work):
        info = json.loads((s / "meta" / SHARD_FILE).read_text())
        covered |= set(info["slots"])
        skipped |= set(info["skipped_slots"])
    return covered, len(covered) - len(skipped)


def _next_slots(covered: set, n: int) -> list[int]:
    out, s = [], 0
    while len(out) < n:
        if s not in covered:
            out.append(s)
        s += 1
    return out


def _chunks(slots: list[int], cfg: GenerateConfig) -> list[list[int]]:
    size = max(1, min(cfg.shard_size, math.ceil(len(slots) / cfg.num_workers)))
    return [slots[i : i + size] for i in range(0, len(slots), size)]


def _run_local(cfg: GenerateConfig, jobs, work: Path, progress: Progress) -> None:
    cfg_dict = asdict(cfg)
    if cfg.num_workers == 1:
        for slots in jobs:
            generate_shard(cfg_dict, slots, str(work), progress)
        return
    import multiprocessing as mp

    ctx = mp.get_context("spawn")  # fresh interpreters: no inherited GL contexts or locks
    # one core per worker: thread pools sized to the machine in every worker oversubscribe it
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "LP_NUM_THREADS"):  # LP: Mesa llvmpipe
        os.environ.setdefault(var, "1")
    with ctx.Manager() as manager:
        q = manager.Queue()
        with ProcessPoolExecutor(max_workers=cfg.num_workers, mp_context=ctx) as pool:
            pending = {pool.submit(_worker, cfg_dict, s, str(work), q) for s in jobs}
            seen = {}  # every worker process, kept: a broken pool forgets its dead ones and their exit codes
            try:
                while pending:
                    seen.update(getattr(pool, "_processes", None) or {})
                    done, pending = wait(pending, timeout=0.2, return_when=FIRST_COMPLETED)
                    _drain(q, progress)
                    for f in done:
                        f.result()  # re-raise a worker's error here
                _drain(q, progress)
            except BaseException as err:
                for f in pending:
                    f.cancel()
                seen.update(getattr(pool, "_processes", None) or {})
                procs = list(seen.values())
                for p in procs:
                    p.terminate()  # a half-written shard is discarded on the next run
                if isinstance(err, BrokenProcessPool):  # Python's message does not say what to do
                    raise RuntimeError(_worker_died_message(procs, work)) from err
                raise


def _exit_codes(procs, timeout: float = 10.0) -> list[int | None]:
    """Each process's exit code, waiting for it to be known. The pool's own thread reaps its dead
    workers concurrently, and a poll that loses that race reads None for a process already dead."""
    deadline = time.monotonic() + timeout
    for p in procs:
        p.join(max(0.0, deadline - time.monotonic()))
    while any(p.exitcode is None for p in procs) and time.monotonic() < deadline:
        time.sleep(0.05)  # the other thread's reap sets the code
    return [p.exitcode for p in procs]


def _worker_died_message(procs, work: Path) -> str:
    codes = sorted({c for c in _exit_codes(procs) if c not in (None, 0, -15)})  # -15: our own terminate()
    why = f" (exit code {', '.join(map(str, codes))}; -9 is SIGKILL, e.g. the out-of-memory killer)" if codes else ""
    return (f"a generation worker process died{why}. The {len(committed_shards(work))} finished shards are kept: "
            "rerun the same command to resume from them (fewer --num_workers or a smaller --image_size "
            "use less memory)")


def _worker(cfg_dict, slots, work, q):
    return generate_shard(cfg_dict, slots, work, lambda *e: q.put(e))


def _drain(q, progress):
    while not q.empty():
        progress(*q.get())


def generate(cfg: GenerateConfig) -> dict:
    """Generate until `num_episodes` are kept (resuming what exists); returns the output summary."""
    cfg.validate()
    root = cfg.root_path
    work = work_dir_for(root)
    recover(root)
    identity = cfg.identity()
    covered, kept = _state(root, work, identity)
    work.mkdir(parents=True, exist_ok=True)
    (work / CONFIG_FILE).write_text(json.dumps(identity))
    removed = clean_partial(work)
    if removed:
        print(f"seawave-generate: discarded {removed} unfinished shard(s) of an interrupted run", file=sys.stderr)
    progress = Progress(cfg.num_episodes, min(kept, cfg.num_episodes), cfg.progress)
    t0 = time.perf_counter()
    try:
        for _ in range(cfg.max_attempts + 1):  # extra rounds replace slots whose attempts all failed
            need = cfg.num_episodes - kept
            if need <= 0:
                break
            jobs = _chunks(_next_slots(covered, need), cfg)
            if cfg.backend == "ray":
                from seawave_sim.datagen.ray_backend import run_on_ray

                run_on_ray(cfg, jobs, work, progress)
            else:
                _run_local(cfg, jobs, work, progress)
            covered, kept = _state(root, work, identity)
    finally:
        progress.close()
    wall = time.perf_counter() - t0
    shards = committed_shards(work)
    prev = read_summary(root)
    if shards or prev is None:
        summary = merge_into(root, cfg.repo_id, shards, identity, extra={"config": asdict(cfg)},
                             pack_files=cfg.pack_files)
        shutil.rmtree(work, ignore_errors=True)
    else:
        summary = prev
        shutil.rmtree(work, ignore_errors=True)
    summary["wall_s"] = wall
    if cfg.push_to_hub:
        from seawave_sim.datagen.hub import push

        push(root, cfg.repo_id, private=cfg.private, license=cfg.license)
    return summary


def report(summary: dict) -> str:
    c = summary["counts"]
    lines = [f"{summary['episodes']} episodes in the dataset; expert success per skill (kept / attempts):"]
    for skill, n in sorted(c["attempts"].items()):
        k = c["kept"].get(skill, 0)
        fails = ", ".join(f"{r}={v}" for r, v in sorted(c["failures"].get(skill, {}).items()))
        lines.append(f"  {skill:12s} {k:5d} / {n:5d} = {100 * k / max(n, 1):5.1f}%" + (f"  (failed: {fails})" if fails else ""))
    if summary["skipped_slots"]:
        lines.append(f"  {len(summary['skipped_slots'])} slot(s) skipped after --max_attempts failures")
    return "\n".join(lines)
