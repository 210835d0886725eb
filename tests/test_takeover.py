"""scripts/takeover_demos.py: recovery demonstrations that start where a policy left the episode."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
from surfer_fixtures import tiny_config

from lerobot_surfer.modeling_surfer import SurferPolicy
from lerobot_surfer.processor_surfer import make_surfer_pre_post_processors

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

import takeover_demos  # noqa: E402

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "takeover_demos.py"


def _wrist_checkpoint(tmp_path: Path) -> Path:
    """An untrained hand-camera Surfer saved as lerobot-train saves one: it moves the arm somewhere."""
    base, meta = tiny_config()
    features = {k: v for k, v in base.input_features.items() if k != "observation.images.front"}
    features["observation.images.wrist"] = base.input_features["observation.images.front"]
    cfg, _ = tiny_config(input_features=features)
    stats = dict(meta.stats)
    stats["observation.images.wrist"] = stats["observation.images.front"]
    ckpt = tmp_path / "pretrained_model"
    for part in (SurferPolicy(cfg), *make_surfer_pre_post_processors(cfg, dataset_stats=stats)):
        part.save_pretrained(ckpt)
    return ckpt


def test_takeover_episodes_start_where_the_policy_left_the_arm_and_the_expert_finishes_them(tmp_path):
    ckpt, out = _wrist_checkpoint(tmp_path), tmp_path / "takeover"
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    proc = subprocess.run([sys.executable, str(SCRIPT), str(ckpt), str(out), "local/takeover", "2", "--num_workers=1",
                           "--first_step=3", "--last_step=6", "--image_size=32", "--shard_size=2"],
                          capture_output=True, text=True, timeout=600, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    info = json.loads((out / "meta" / "info.json").read_text())
    assert info["total_episodes"] == 2
    assert set(info["features"]) >= {"observation.images.wrist", "observation.state", "action",
                                     "observation.environment_state"}
    assert "observation.images.front" not in info["features"]
    records = [json.loads(line) for line in (out / "meta" / "seawave_episodes.jsonl").read_text().splitlines()]
    assert [r["skill"] for r in records] == ["pick", "place"]  # the slots cycle through the skills

    import pyarrow.parquet as pq

    table = pq.read_table(next((out / "data").glob("chunk-*/file-*.parquet"))).to_pandas()
    for r in records:
        k = r["takeover"]["policy_steps"]
        assert 3 <= k <= 6 and len(r["takeover"]["prefix_actions"]) == k
        frames = table[table.episode_index == r["episode_index"]].sort_values("frame_index")
        assert len(frames) == r["length"] > 0
        actions = np.stack(frames["action"].to_numpy())
        assert np.all(actions[:, 3:5] == 0.0)  # level, as the commanded expert's demonstrations are
        # the first recorded frame is the physics state the policy's k steps reach from the spec,
        # and the recorded expert actions from there succeed
        state, label, success = takeover_demos.replay(r, actions)
        np.testing.assert_allclose(np.stack(frames["observation.state"].to_numpy())[0], state, atol=1e-5)
        np.testing.assert_allclose(np.stack(frames["observation.environment_state"].to_numpy())[0], label, atol=1e-5)
        assert success
        reset_state, _, _ = takeover_demos.replay({**r, "takeover": {"prefix_actions": []}})
        assert np.abs(state[:3] - reset_state[:3]).max() > 1e-3  # the policy had moved the arm


def test_takeover_refuses_bad_arguments_before_any_work(tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), "ckpt", str(tmp_path / "o"), "local/x", "3"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0 and "multiple of" in proc.stderr
    assert not (tmp_path / "o").exists() and not (tmp_path / "o.shards").exists()
    proc = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "none"), str(tmp_path / "o"), "local/x", "50"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0 and "no config.json" in proc.stderr
    assert not (tmp_path / "o").exists() and not (tmp_path / "o.shards").exists()
    proc = subprocess.run([sys.executable, str(SCRIPT), "ckpt", str(tmp_path / "o"), "local/x", "50", "--seed"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "malformed --seed" in proc.stderr and "--num_workers=INT" in proc.stderr
    help_ = subprocess.run([sys.executable, str(SCRIPT), "--help"], capture_output=True, text=True, timeout=120)
    assert help_.returncode == 0 and "N_EPISODES" in help_.stdout
