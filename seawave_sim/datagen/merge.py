"""Merging committed shards (and a previous output) into the output dataset, atomically.

The merge uses LeRobot's own `aggregate_datasets`, writes into a temporary folder, then swaps it
in with renames, so the output folder always holds a complete dataset (old or new).
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

from seawave_sim.datagen.shards import (
    EPISODES_FILE,
    SHARD_FILE,
    SUMMARY_FILE,
    add_counts,
    counts_to_json,
    empty_counts,
    read_jsonl,
)


def work_dir_for(root: Path) -> Path:
    return root.parent / f".{root.name}.seawave-work"


def _old(root: Path) -> Path:
    return root.parent / f".{root.name}.seawave-old"


def recover(root: Path) -> None:
    """Finish or undo a swap that a crash interrupted."""
    old = _old(root)
    if old.exists():
        if root.exists() and (root / "meta" / SUMMARY_FILE).exists():
            shutil.rmtree(old, ignore_errors=True)
        else:
            shutil.rmtree(root, ignore_errors=True)
            os.replace(old, root)


def read_summary(root: Path) -> dict | None:
    p = root / "meta" / SUMMARY_FILE
    return json.loads(p.read_text()) if p.exists() else None


def merge_into(root: Path, repo_id: str, shards: list[Path], identity: dict, extra: dict | None = None,
               pack_files: bool = False) -> dict:
    """Merge `shards` after the existing output at `root` (if any); returns the new summary.

    `pack_files=False` keeps every source mp4 and data parquet as its own file (LeRobot's
    `concatenate_videos=False, concatenate_data=False`): packing appends each shard by rewriting
    the whole destination video (re-muxed) and parquet file, a cost that grows with the square of
    the shard count. LeRobot always packs the small per-episode metadata."""
    from lerobot.datasets.aggregate import aggregate_datasets

    prev = read_summary(root)
    inputs, records = [], []
    counts = empty_counts()
    covered, skipped = set(), set()
    if prev is not None:
        if prev["episodes"] > 0:
            inputs.append(root)
        records += read_jsonl(root / "meta" / EPISODES_FILE)
        add_counts(counts, prev["counts"])
        covered |= set(prev["covered_slots"])
        skipped |= set(prev["skipped_slots"])
    for s in shards:
        info = json.loads((s / "meta" / SHARD_FILE).read_text())
        if set(info["slots"]) <= covered:
            continue  # already merged by a run that died before cleaning up
        if info["episodes"] > 0:
            inputs.append(s)
        records += read_jsonl(s / "meta" / EPISODES_FILE)
        add_counts(counts, info)
        covered |= set(info["slots"])
        skipped |= set(info["skipped_slots"])
    tmp = root.parent / f".{root.name}.seawave-merge"
    shutil.rmtree(tmp, ignore_errors=True)
    if inputs:
        aggregate_datasets(repo_ids=[repo_id] * len(inputs), aggr_repo_id=repo_id, roots=inputs, aggr_root=tmp,
                           concatenate_videos=pack_files, concatenate_data=pack_files)
    else:
        (tmp / "meta").mkdir(parents=True)
    for i, r in enumerate(records):  # aggregate_datasets keeps input order: indices follow it
        r["episode_index"] = i
    info_path = tmp / "meta" / "info.json"
    if info_path.exists():
        n = json.loads(info_path.read_text())["total_episodes"]
        if n != len(records):
            raise RuntimeError(f"merge produced {n} episodes but {len(records)} episode records")
    bytes_total = sum(f.stat().st_size for f in tmp.rglob("*") if f.is_file())
    summary = {
        "generator": "seawave-generate",
        "identity": identity,
        "episodes": len(records),
        "covered_slots": sorted(covered),
        "skipped_slots": sorted(skipped),
        "counts": counts_to_json(counts),
        "dataset_bytes": bytes_total,
        **(extra or {}),
    }
    with open(tmp / "meta" / EPISODES_FILE, "w") as f:
        f.writelines(json.dumps(r) + "\n" for r in records)
    (tmp / "meta" / SUMMARY_FILE).write_text(json.dumps(summary, indent=1))
    old = _old(root)
    if root.exists():
        os.replace(root, old)
    os.replace(tmp, root)
    shutil.rmtree(old, ignore_errors=True)
    return summary
