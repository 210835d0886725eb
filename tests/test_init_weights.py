"""`--policy.init_weights`: a new policy starts from saved SurferModel weights (bind first, then act;
docs/EXPERIMENTS.md, series Y), and `scripts/probe_binding.py train --save` writes such a file."""

import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from surfer_fixtures import tiny_config

from lerobot_surfer.modeling_surfer import SurferPolicy

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))


def _same(a: dict, b: dict) -> list[str]:
    return [k for k in a if k in b and a[k].shape == b[k].shape and torch.equal(a[k], b[k])]


def test_matching_tensors_are_loaded_and_the_rest_keep_their_initialisation(tmp_path):
    torch.manual_seed(0)
    donor = SurferPolicy(tiny_config(use_scene_prediction=False, chunk_size=4, n_action_steps=2)[0])
    path = tmp_path / "donor.pt"
    torch.save({"state_dict": donor.model.state_dict(), "steps": 3}, path)
    torch.manual_seed(1)
    # another chunk size: the action head's output layer has another shape and must be left alone
    policy = SurferPolicy(tiny_config(use_scene_prediction=False, chunk_size=6, n_action_steps=2,
                                      init_weights=str(path))[0])
    torch.manual_seed(1)
    fresh = SurferPolicy(tiny_config(use_scene_prediction=False, chunk_size=6, n_action_steps=2)[0])
    got, own, init = donor.model.state_dict(), policy.model.state_dict(), fresh.model.state_dict()
    loaded = set(_same(got, own))
    assert any(k.startswith("backbone.") for k in loaded)
    assert any(k.startswith("token_learner.") for k in loaded) and any(k.startswith("action_predictor.") for k in loaded)
    mismatched = [k for k in own if k in got and got[k].shape != own[k].shape]
    assert mismatched, "the chunk size should change the action head's shape"
    for k in mismatched:  # kept as initialised (same seed as `fresh`), not zeroed or half-copied
        assert torch.equal(own[k], init[k])
    # learned tensors differ between the two seeds, so loading is what made them equal
    assert not torch.equal(init["token_proj.weight"], got["token_proj.weight"])
    assert torch.equal(own["token_proj.weight"], got["token_proj.weight"])


def test_a_checkpoint_loads_without_its_init_file(tmp_path):
    torch.manual_seed(0)
    donor = SurferPolicy(tiny_config(use_scene_prediction=False)[0])
    path = tmp_path / "donor.pt"
    torch.save(donor.model.state_dict(), path)  # a bare state dict is accepted too
    policy = SurferPolicy(tiny_config(use_scene_prediction=False, init_weights=str(path))[0])
    with torch.no_grad():
        policy.model.token_proj.weight.add_(1.0)  # "trained" after the start
    policy.save_pretrained(tmp_path / "ckpt")
    path.unlink()  # the checkpoint's own weights win; the start file is not needed to load it
    loaded = SurferPolicy.from_pretrained(tmp_path / "ckpt")
    assert loaded.config.init_weights == str(path)
    assert torch.equal(loaded.model.token_proj.weight, policy.model.token_proj.weight)


def test_bad_init_weights_are_refused_with_the_reason(tmp_path):
    with pytest.raises(FileNotFoundError, match="init_weights"):
        SurferPolicy(tiny_config(init_weights=str(tmp_path / "missing.pt"))[0])
    other = tmp_path / "other.pt"
    torch.save({"state_dict": {"some.other.weight": torch.zeros(3)}}, other)
    with pytest.raises(ValueError, match="shares no parameter"):
        SurferPolicy(tiny_config(init_weights=str(other))[0])


def _scenes(path, n: int, rng, camera: str = "wrist"):
    objects = np.full((n, 8, 2), np.nan, dtype=np.float32)
    objects[:, :3] = rng.uniform(0.3, 0.7, (n, 3, 2))
    label = np.zeros((n, 8), dtype=np.float32)
    label[:, :2] = objects[:, 0] - np.array([0.3, 0.0])
    label[:, 6] = 1.0
    np.savez(path, camera=np.array(camera), image=rng.integers(0, 255, (n, 96, 96, 3), dtype=np.uint8),
             text=np.array(["pick up the red cup", "push the blue bowl"] * (n // 2)), label=label,
             objects=objects, level=np.resize([2, 3, 4], n), skill=np.array(["pick", "push_front"] * (n // 2)))


def test_the_binding_probe_saves_weights_a_policy_starts_from(tmp_path):
    import probe_binding

    rng = np.random.default_rng(0)
    _scenes(tmp_path / "train.npz", 8, rng)
    _scenes(tmp_path / "test.npz", 4, rng)
    _scenes(tmp_path / "front.npz", 4, rng, camera="front")
    with pytest.raises(SystemExit, match="same --camera"):
        probe_binding.main(["train", str(tmp_path / "train.npz"), str(tmp_path / "front.npz"), "--steps=1"])
    out = tmp_path / "probe.pt"
    probe_binding.main(["train", str(tmp_path / "train.npz"), str(tmp_path / "test.npz"), "--steps=2",
                        "--batch_size=4", "--eval_every=2", f"--save={out}", "--policy.film_instruction=true"])
    saved = torch.load(out, weights_only=True)
    assert saved["camera"] == "wrist" and saved["overrides"] == {"film_instruction": True}
    cfg = probe_binding._config({"film_instruction": True, "init_weights": str(out)})
    policy = SurferPolicy(cfg)
    own = policy.model.state_dict()
    # the probe's architecture is the policy's: every tensor it trained is the policy's start
    assert set(saved["state_dict"]) == set(own)
    assert _same(saved["state_dict"], own) == list(saved["state_dict"])
