"""The Hub dataset card (rendered from dataset_cards/) and the push through LeRobot."""

from __future__ import annotations

import json
import shlex
from collections import Counter
from pathlib import Path

from seawave_sim.datagen.shards import EPISODES_FILE, SUMMARY_FILE, read_jsonl

CARD_TEMPLATE = Path(__file__).resolve().parents[2] / "dataset_cards" / "seawave_dataset_card.md"
TAGS = ["LeRobot", "seawave", "surfer", "simulation", "mujoco", "franka", "language-conditioned"]


def card_context(root: Path, repo_id: str, license: str = "apache-2.0") -> dict:
    info = json.loads((root / "meta" / "info.json").read_text())
    summary = json.loads((root / "meta" / SUMMARY_FILE).read_text())
    recs = read_jsonl(root / "meta" / EPISODES_FILE)
    cfg = summary.get("config", {})
    skills = cfg.get("skills") or sorted({r["skill"] for r in recs})
    levels = sorted({r["level"] for r in recs})
    per = Counter((r["level"], r["skill"]) for r in recs)
    level_rows = [{"level": lv, "counts": [per[(lv, s)] for s in skills], "total": sum(per[(lv, s)] for s in skills)}
                  for lv in levels]
    c = summary["counts"]
    success_rows = []
    for s in skills:
        n, k = c["attempts"].get(s, 0), c["kept"].get(s, 0)
        fails = ", ".join(f"{r}: {v}" for r, v in sorted(c["failures"].get(s, {}).items())) or "-"
        success_rows.append({"skill": s, "kept": k, "attempts": n,
                             "rate": f"{100 * k / n:.1f}%" if n else "-", "failures": fails})
    inst = {lv: len({r["instruction"] for r in recs if r["level"] == lv}) for lv in levels}
    tables = Counter(r["spec"]["scene"]["table"] for r in recs).most_common()
    objects = Counter(o["name"] for r in recs for o in r["spec"]["scene"]["objects"]).most_common()
    features = [{"key": k, "dtype": v["dtype"], "shape": tuple(v["shape"]), "names": v.get("names")}
                for k, v in info["features"].items()]
    args = [f"--{k}=[{','.join(map(str, cfg[k]))}]" if isinstance(cfg[k], list) else f"--{k}={cfg[k]}" for k in
            ("repo_id", "num_episodes", "levels", "skills", "variant", "object_set", "image_size", "wrist_camera", "fps",
             "seed")
            if k in cfg]
    nbytes = summary.get("dataset_bytes", 0)
    return {
        "repo_id": repo_id, "codebase_version": info.get("codebase_version"), "fps": info["fps"],
        "total_episodes": info["total_episodes"], "total_frames": info["total_frames"],
        "dataset_mb": f"{nbytes / 1e6:.1f}", "bytes_per_episode_kb": f"{nbytes / 1e3 / max(len(recs), 1):.0f}",
        "num_tasks": info.get("total_tasks", len({r['instruction'] for r in recs})),
        "instructions_per_level": sorted(inst.items()), "robot_type": info.get("robot_type"),
        "skills": skills, "level_rows": level_rows, "success_rows": success_rows,
        "tables": tables, "objects": objects, "features": features,
        "command": "seawave-generate " + " ".join(shlex.quote(a) for a in args), "license": license,
    }


def render_card(root: str | Path, repo_id: str, license: str = "apache-2.0"):
    """A huggingface_hub DatasetCard with LeRobot's YAML header (so the Hub viewer finds the
    parquet files) and the SeaWave body."""
    from huggingface_hub import DatasetCard, DatasetCardData

    if not CARD_TEMPLATE.exists():
        raise FileNotFoundError(f"dataset card template not found at {CARD_TEMPLATE}")
    data = DatasetCardData(license=license, tags=TAGS, task_categories=["robotics"],
                           configs=[{"config_name": "default", "data_files": "data/*/*.parquet"}])
    return DatasetCard.from_template(data, template_path=str(CARD_TEMPLATE),
                                     **card_context(Path(root), repo_id, license))


def push(root: str | Path, repo_id: str, private: bool = False, license: str = "apache-2.0") -> None:
    """Upload with LeRobot's own push (files, version tag), then replace its generic card."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    card = render_card(root, repo_id, license)  # fail before uploading anything
    ds = LeRobotDataset(repo_id, root=root)
    ds.push_to_hub(tags=TAGS[1:], license=license, private=private)
    card.push_to_hub(repo_id, repo_type="dataset")
