"""Shards: the unit of work, of resume and of distribution.

A shard is a complete, finalized LeRobotDataset for a list of slots, plus
`meta/seawave_episodes.jsonl` (one record per kept episode: enough to rebuild and replay it) and
`meta/seawave_shard.json` (slots covered, per-skill attempt/kept/failure counts, timings). It is
written under `tmp-*` and renamed to `shard-<first slot>` only when complete, so a shard on disk
is either whole or absent; leftovers of a killed run are deleted on the next start.
"""

from __future__ import annotations

import json
import os
import shutil
import time
from collections import defaultdict
from pathlib import Path

from seawave_sim.datagen.expert_noise import ExpertNoise
from seawave_sim.datagen.episode import (
    features,
    make_spec,
    run_attempt,
    slot_task,
    valid_combos,
)
from seawave_sim.planning import PlannerConfig
from seawave_sim.scene import SpecError

EPISODES_FILE = "seawave_episodes.jsonl"
SHARD_FILE = "seawave_shard.json"
SUMMARY_FILE = "seawave_generation.json"
ROBOT_TYPE = "franka_panda"


def empty_counts() -> dict:
    return {"attempts": defaultdict(int), "kept": defaultdict(int),
            "failures": defaultdict(lambda: defaultdict(int)), "timing": defaultdict(float), "bytes": 0}


def counts_to_json(c: dict) -> dict:
    return {"attempts": dict(c["attempts"]), "kept": dict(c["kept"]),
            "failures": {k: dict(v) for k, v in c["failures"].items()}, "timing": dict(c["timing"]), "bytes": c["bytes"]}


def add_counts(acc: dict, c: dict) -> None:
    for k, v in c["attempts"].items():
        acc["attempts"][k] += v
    for k, v in c["kept"].items():
        acc["kept"][k] += v
    for k, v in c["failures"].items():
        for r, n in v.items():
            acc["failures"][k][r] += n
    for k, v in c["timing"].items():
        acc["timing"][k] += v
    acc["bytes"] += c.get("bytes", 0)


def shard_name(slots) -> str:
    return f"shard-{min(slots):07d}"


def folder_bytes(p: Path) -> int:
    return sum(f.stat().st_size for f in p.rglob("*") if f.is_file())


def generate_shard(cfg_dict: dict, slots: list[int], work_dir: str, events=None) -> dict:
    """Fill `slots` with successful episodes and commit them as one shard (runs in a worker).

    `events(kind, skill, reason)` is called per attempt ("kept" / "failed") for progress bars."""
    from lerobot.configs.video import RGBEncoderConfig
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from seawave_sim.datagen.config import GenerateConfig

    _quiet()
    cfg = GenerateConfig(**cfg_dict)
    work = Path(work_dir)
    final = work / shard_name(slots)
    if final.exists():
        return json.loads((final / "meta" / SHARD_FILE).read_text())
    tmp = work / f"tmp-{min(slots):07d}-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    ds = LeRobotDataset.create(repo_id=cfg.repo_id, fps=cfg.fps, features=features(cfg.image_size, cfg.wrist_camera), root=tmp,
                               robot_type=ROBOT_TYPE, use_videos=True,
                               rgb_encoder=RGBEncoderConfig(vcodec=cfg.vcodec),
                               streaming_encoding=cfg.streaming_encoding,
                               # LeRobot drops a frame (with a warning) when its encoder queue is full
                               # for 0.1 s, which shifts every later frame of that video by one: a
                               # queue that holds a whole episode never fills (it drains per episode)
                               encoder_queue_maxsize=cfg.episode_length + 1,
                               encoder_threads=1 if cfg.num_workers > 1 else None)
    planner = PlannerConfig(time_budget=cfg.planner_time_budget, orientation_reference=cfg.expert_orientation)
    noise = ExpertNoise(cfg.expert_noise)
    counts = empty_counts()
    combos = valid_combos(tuple(cfg.levels), tuple(cfg.skills), cfg.variant, cfg.object_set)
    records, skipped = [], []
    for slot in slots:
        kept = False
        for attempt in range(cfg.max_attempts):
            try:
                spec, seed = make_spec(cfg, slot, attempt)
            except SpecError:  # this seed's scene could not be laid out: try the next one
                counts["failures"][slot_task(slot, combos)[1]]["scene"] += 1
                continue
            a = run_attempt(spec, seed, cfg.image_size, cfg.episode_length, planner, wrist_camera=cfg.wrist_camera,
                            noise=noise)
            counts["attempts"][spec.skill] += 1
            for k, v in a.timing.items():
                counts["timing"][k] += v
            if not a.success:
                counts["failures"][spec.skill][a.reason] += 1
                if events:
                    events("failed", spec.skill, a.reason)
                continue
            t = time.perf_counter()
            for cams, st, act in zip(a.images, a.states, a.actions):
                images = {f"observation.images.{cam}": img for cam, img in cams.items()}
                ds.add_frame({**images, "observation.state": st, "action": act, "task": a.task})
            ds.save_episode()
            counts["timing"]["encode_s"] += time.perf_counter() - t
            counts["kept"][spec.skill] += 1
            records.append({"episode_index": len(records), "slot": slot, "attempt": attempt, "seed": seed,
                            "level": spec.level, "skill": spec.skill, "target": spec.target,
                            "reference": spec.reference, "instruction": a.task,
                            "instruction_id": spec.instruction_id, "variant": spec.variant,
                            "length": len(a.actions), "plan_stats": a.plan_stats, "spec": spec.to_dict(),
                            **({"expert_noise": noise.to_record()} if noise.enabled else {})})
            if events:
                events("kept", spec.skill, "")
            kept = True
            break
        if not kept:
            skipped.append(slot)
    t = time.perf_counter()
    if records:
        ds.finalize()
        check_video_frames(tmp)
    else:  # LeRobot cannot represent an empty dataset: keep only the bookkeeping
        del ds
        shutil.rmtree(tmp, ignore_errors=True)
        (tmp / "meta").mkdir(parents=True)
    counts["timing"]["encode_s"] += time.perf_counter() - t
    counts["bytes"] = folder_bytes(tmp)
    summary = {"slots": list(slots), "skipped_slots": skipped, "episodes": len(records), **counts_to_json(counts)}
    with open(tmp / "meta" / EPISODES_FILE, "w") as f:
        f.writelines(json.dumps(r) + "\n" for r in records)
        f.flush()
        os.fsync(f.fileno())
    (tmp / "meta" / SHARD_FILE).write_text(json.dumps(summary))
    try:
        os.replace(tmp, final)  # the commit point: atomic on one filesystem
    except OSError:
        if not (final / "meta" / SHARD_FILE).exists():
            raise
        shutil.rmtree(tmp, ignore_errors=True)  # an orphaned worker of a killed run got there first
    return summary


def check_video_frames(root: Path) -> None:
    """Every camera's videos hold exactly one frame per recorded step (read from the containers'
    headers, no decoding): a missing frame would pair each later image with the wrong action."""
    from seawave_sim.datagen.check_videos import video_faults

    faults = video_faults(root)
    if faults:
        raise RuntimeError("; ".join(f.describe() for f in faults))


def _quiet() -> None:
    """Per-episode chatter (SVT-AV1's config dump, ffmpeg's muxer notes, datasets' Map bars)
    would bury the progress bar."""
    os.environ.setdefault("SVT_LOG", "1")
    import datasets

    from seawave_sim.video_decoder import install_log_filter

    install_log_filter()  # torchcodec's loading traceback (where FFmpeg is missing) in one line

    datasets.disable_progress_bars()
    try:
        import av.logging

        av.logging.set_libav_level(av.logging.ERROR)  # LeRobot restores libav's own stderr logger
    except (ImportError, AttributeError):
        pass


def read_jsonl(path: Path) -> list[dict]:
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def committed_shards(work: Path) -> list[Path]:
    return sorted(p for p in work.glob("shard-*") if (p / "meta" / SHARD_FILE).exists())


def clean_partial(work: Path) -> int:
    """Remove what a killed run left half-written; returns how many folders were removed."""
    n = 0
    for p in list(work.glob("tmp-*")) + [p for p in work.glob("shard-*") if not (p / "meta" / SHARD_FILE).exists()]:
        shutil.rmtree(p, ignore_errors=True)
        n += 1
    return n
