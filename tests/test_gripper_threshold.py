"""`gripper_threshold`: the postprocessor opens or closes the gripper; `scripts/set_inference.py`
writes a checkpoint copy with another inference setting that loads back with it."""

import importlib.util
import json
from pathlib import Path

import pytest
import torch
from surfer_fixtures import tiny_config

from lerobot.processor import PolicyProcessorPipeline
from lerobot.processor.converters import policy_action_to_transition, transition_to_policy_action
from lerobot_surfer.configuration_surfer import SurferConfig
from lerobot_surfer.modeling_surfer import SurferPolicy
from lerobot_surfer.processor_surfer import GripperThresholdProcessorStep, make_surfer_pre_post_processors

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "set_inference.py"


def _set_inference(*args: str) -> int:
    """The script's main(), in this process (a subprocess would spend seconds importing lerobot)."""
    spec = importlib.util.spec_from_file_location("set_inference", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    try:
        return module.main([str(a) for a in args])
    except SystemExit as e:  # argparse's errors
        return e.code


def test_the_step_sets_only_the_gripper_to_open_or_closed():
    action = torch.tensor([[0.01, -0.02, 0.03, 0.0, 0.0, 0.1, 0.49], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.51]])
    out = GripperThresholdProcessorStep(threshold=0.5).action(action)
    assert out[:, -1].tolist() == [0.0, 1.0]
    assert torch.equal(out[:, :-1], action[:, :-1])
    assert action[0, -1] == pytest.approx(0.49)  # the input is not changed in place


def test_the_config_refuses_a_threshold_outside_the_command_range():
    with pytest.raises(ValueError, match="gripper_threshold"):
        SurferConfig(gripper_threshold=1.5)


def _saved_checkpoint(tmp_path, **overrides) -> Path:
    cfg, meta = tiny_config(**overrides)
    ckpt = tmp_path / "run" / "checkpoints" / "000010" / "pretrained_model"
    pre, post = make_surfer_pre_post_processors(cfg, dataset_stats=meta.stats)
    for part in (SurferPolicy(cfg), pre, post):
        part.save_pretrained(ckpt)
    (ckpt / "train_config.json").write_text(json.dumps({"job_name": "tiny"}))
    return ckpt


def _postprocessor(path: Path) -> PolicyProcessorPipeline:
    return PolicyProcessorPipeline.from_pretrained(path, config_filename="policy_postprocessor.json",
                                                   to_transition=policy_action_to_transition,
                                                   to_output=transition_to_policy_action)


def test_a_policy_trained_with_a_threshold_saves_it_in_its_postprocessor(tmp_path):
    ckpt = _saved_checkpoint(tmp_path, gripper_threshold=0.5)
    post = _postprocessor(ckpt)
    assert any(isinstance(s, GripperThresholdProcessorStep) for s in post.steps)
    gripper = post(torch.randn(16, 7) * 5)[:, -1]  # unnormalised, then thresholded
    assert set(gripper.tolist()) <= {0.0, 1.0}


def test_set_inference_writes_a_copy_that_thresholds_and_one_that_does_not(tmp_path):
    ckpt = _saved_checkpoint(tmp_path)
    raw = torch.randn(64, 7) * 5
    assert len(set(_postprocessor(ckpt)(raw)[:, -1].tolist())) > 2  # a continuous command
    on, off = tmp_path / "on", tmp_path / "off"
    for src, dst, value in ((ckpt, on, "0.5"), (on, off, "none")):
        assert _set_inference(src, dst, f"--gripper_threshold={value}") == 0
    assert set(_postprocessor(on)(raw)[:, -1].tolist()) <= {0.0, 1.0}
    assert torch.equal(_postprocessor(off)(raw), _postprocessor(ckpt)(raw))
    assert json.loads((on / "config.json").read_text())["gripper_threshold"] == 0.5
    assert json.loads((on / "train_config.json").read_text())["job_name"] == "tiny@000010,gripper_threshold=0.5"
    # the weights are the checkpoint's own
    assert (on / "model.safetensors").read_bytes() == (ckpt / "model.safetensors").read_bytes()


def test_set_inference_refuses_a_bad_value_and_leaves_nothing(tmp_path, capsys):
    ckpt = _saved_checkpoint(tmp_path)
    out = tmp_path / "bad"
    assert _set_inference(ckpt, out, "--gripper_threshold=1.5") == 2
    assert "(0, 1)" in capsys.readouterr().err
    assert not out.exists() and not out.with_name("bad.partial").exists()
    assert _set_inference(ckpt, out) == 2  # nothing to change: the valid settings are named
    assert "--gripper_threshold" in capsys.readouterr().err
    assert _set_inference(ckpt, out, "--chunk_size=3") == 2  # not an inference setting
    assert "unrecognized arguments" in capsys.readouterr().err
