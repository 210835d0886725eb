"""The benchmark loads a `surfer` checkpoint (a plugin policy type) the way lerobot-eval does."""

import json
import subprocess
import sys
from pathlib import Path

from surfer_fixtures import tiny_batch, tiny_config

from lerobot_surfer.modeling_surfer import SurferPolicy
from lerobot_surfer.processor_surfer import make_surfer_pre_post_processors


def _benchmark_checkpoint(cfg, meta, tmp_path, n_episodes: int, episode_length: int) -> dict:
    """Save a fresh policy with its processors and run seawave-benchmark on it; results.json."""
    policy = SurferPolicy(cfg)
    pre, post = make_surfer_pre_post_processors(cfg, dataset_stats=meta.stats)
    ckpt = tmp_path / "pretrained_model"
    for part in (policy, pre, post):
        part.save_pretrained(ckpt)
    out = tmp_path / "bench"
    args = [f"--policies=[{ckpt}]", "--floor=false", "--tasks=[level_1]", f"--n_episodes={n_episodes}",
            "--image_size=32", f"--episode_length={episode_length}", "--batch_size=1", "--chart=false",
            f"--output_dir={out}"]
    # a fresh process, as a user runs it: nothing has imported lerobot_surfer beforehand
    cli = Path(sys.executable).with_name("seawave-benchmark")
    proc = subprocess.run([str(cli), *args], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads((out / "results.json").read_text())


def test_benchmark_runs_a_saved_surfer_checkpoint(tmp_path):
    cfg, meta = tiny_config()
    tiny_batch(cfg, meta, batch_size=1)  # the training path works on this config
    results = _benchmark_checkpoint(cfg, meta, tmp_path, n_episodes=2, episode_length=4)["results"]
    (label,) = results
    assert results[label]["level_1"]["n_episodes"] == 2


def test_benchmark_feeds_the_wrist_camera_to_a_checkpoint_that_reads_it(tmp_path):
    """A two-camera checkpoint: the benchmark turns the hand camera on by itself (the policy would
    fail on a missing observation.images.wrist) and records that in results.json."""
    base, meta = tiny_config()
    features = dict(base.input_features)
    features["observation.images.wrist"] = features["observation.images.front"]
    cfg, _ = tiny_config(input_features=features)
    assert SurferPolicy(cfg).image_keys == ["observation.images.front", "observation.images.wrist"]
    results = _benchmark_checkpoint(cfg, meta, tmp_path, n_episodes=1, episode_length=3)
    assert results["protocol"]["config"]["wrist_camera"] is True
    (label,) = results["results"]
    assert results["results"][label]["level_1"]["n_episodes"] == 1
