"""The lab notebook's offline and closed-loop diagnostics (scripts/loss_by_skill.py,
scripts/diagnose_policy.py and its rollouts, scripts/policy_traces.py): the numbers
docs/EXPERIMENTS.md quotes from them must mean what it says."""

import json
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

import diagnose_policy  # noqa: E402
import loss_by_skill  # noqa: E402
import policy_traces  # noqa: E402

from seawave_sim.benchmark import policies as pol  # noqa: E402
from seawave_sim.benchmark.protocol import protocol_episodes  # noqa: E402
from seawave_sim.lerobot_env import SeaWaveEnvConfig  # noqa: E402


def test_skill_episodes_groups_a_datasets_episodes_by_skill_and_keeps_the_first_of_each(tmp_path):
    rows = [("pick", 0), ("place", 1), ("pick", 2), ("pick", 3), ("open_door", 4), ("place", 5)]
    (tmp_path / "meta").mkdir()
    (tmp_path / "meta" / "seawave_episodes.jsonl").write_text(
        "".join(json.dumps({"episode_index": e, "skill": s}) + "\n" for s, e in rows))
    assert loss_by_skill.skill_episodes(str(tmp_path), per_skill=2) == {
        "open_door": [4], "pick": [0, 2], "place": [1, 5]}


def test_chunk_mse_averages_each_dimension_over_the_real_steps_of_a_chunk_only():
    true = torch.zeros(2, 4, 7)
    pred = true.clone()
    pred[:, :, 2] = 1.0  # off by one unit in z at every step
    pred[1, 2:, :] = 100.0  # frame 1: its last two steps are padding, any prediction there is ignored
    is_pad = torch.tensor([[False] * 4, [False, False, True, True]])
    err = loss_by_skill.chunk_mse(pred, true, is_pad)
    expected = torch.zeros(2, 7)
    expected[:, 2] = 1.0
    torch.testing.assert_close(err, expected)
    # a checkpoint with a shorter chunk than the labels is scored on its own steps
    torch.testing.assert_close(loss_by_skill.chunk_mse(pred[:, :2], true, is_pad), expected)


def test_around_grasp_aligns_frames_on_the_first_close_and_scores_a_constant_answer_as_unexplained():
    """--around_grasp: steps count from each episode's own first close command (a reopening later
    does not move it; an episode that never closes has none), and a prediction that is one value for
    every frame leaves all of the demonstration's variance unexplained, a perfect one none."""
    import numpy as np

    episode = np.array([0, 0, 0, 0, 1, 1, 1, 2, 2])
    grip = np.array([1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0])
    off = loss_by_skill.close_offsets(episode, grip)
    assert off[:7].tolist() == [-1, 0, 1, 2, -2, -1, 0] and np.isnan(off[7:]).all()
    true = torch.tensor([[0.0, 1.0], [1.0, 1.0], [2.0, 1.0], [3.0, 1.0]])
    constant = torch.full_like(true, 1.5)
    left = loss_by_skill.unexplained(constant, true)
    assert abs(float(left[0]) - 1.0) < 1e-6 and torch.isnan(left[1])  # the second dimension never varies
    assert float(loss_by_skill.unexplained(true, true)[0]) == 0.0


def test_every_diagnose_policy_command_is_a_function_of_the_script():
    """The command line names each diagnostic once (USAGE, checked before torch loads): each must be
    a function the script defines, or `diagnose_policy.py NAME ...` would pass the check and fail later."""
    missing = [c for c in diagnose_policy.USAGE if not callable(getattr(diagnose_policy, c, None))]
    assert not missing and set(diagnose_policy.USAGE) >= {"stages", "gripper", "reach"}, missing


def test_stage_counts_follow_the_expert_through_a_place_episode_and_not_a_random_policy():
    """The stages come from physics state every control step: the expert's place grasps, lifts the
    object 5 cm, sets it down and lets go; random actions lift nothing and succeed at nothing."""
    size = 32
    spec = next(s for s in protocol_episodes("level_1", 95, image_size=size) if s.skill == "place")
    env_cfg = SeaWaveEnvConfig(task="level_1", image_size=size)
    rises = []
    expert = policy_traces.stage_counts(pol.load_policy("expert", env_cfg, None), [spec], size, False, rises=rises)
    assert expert == dict(grasped=1, lifted_5cm=1, set_down=1, released=1, success=1)
    assert len(rises) == 1 and rises[0] > 0.03, rises  # the expert's hand rises right after its grasp
    rises = []
    rand = policy_traces.stage_counts(pol.load_policy("random", env_cfg, None), [spec], size, False, rises=rises)
    assert rand["lifted_5cm"] == 0 and rand["set_down"] == 0 and rand["success"] == 0
    assert len(rises) == rand["grasped"]  # one rise per grasped episode, none otherwise


def test_probe_binding_counts_an_estimate_as_binding_only_when_nearest_the_named_object(tmp_path):
    import numpy as np

    import probe_binding

    nan = np.nan
    # hand at (0.3, 0.0) in both scenes; named object first, NaN rows pad
    objects = np.array([[[0.5, 0.1], [0.5, -0.1], [nan, nan]],
                        [[0.6, 0.0], [0.4, 0.0], [0.6, 0.2]]])
    named = objects[:, 0] - np.array([0.3, 0.0])
    on_target = named.copy()
    between = np.array([[0.2, 0.0], [0.3, 0.15]])  # equidistant, then nearer the third object
    assert probe_binding.nearer_named(objects, named, on_target).tolist() == [True, True]
    assert probe_binding.nearer_named(objects, named, between).tolist() == [False, False]
    assert probe_binding.nearer_named(objects, named, named + np.array([0.0, 0.05])).tolist() == [True, True]
    # a bad override fails before any scene is read
    try:
        probe_binding.main(["train", str(tmp_path / "missing.npz"), str(tmp_path / "missing.npz"), "--policy.dim_model=-1"])
    except ValueError as e:
        assert "dim_model" in str(e)
    else:
        raise AssertionError("a negative dim_model was accepted")


def test_servo_summary_bins_steps_by_the_true_distance_and_reports_medians():
    import numpy as np

    import diagnose_servo

    rows = np.array([[1.0, 0.5, 0.2, 0.1], [2.0, 1.5, 0.4, 0.3], [7.0, 7.0, 1.0, 0.1], [50.0, 5.0, 1.0, 4.0]])
    lines = diagnose_servo.summary(rows)
    assert lines[0].startswith("true x-y 0-3 cm: 2 steps, head x-y error 1.0 cm, z error 0.3 cm, |action x-y| 0.2")
    assert lines[1].startswith("true x-y 6-10 cm: 1 steps, head x-y error 7.0 cm")
    assert lines[2].startswith("true x-y 20-100 cm: 1 steps") and len(lines) == 3  # empty bins are left out
