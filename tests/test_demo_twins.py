"""scripts/demo_twins.py: the same arm state asked for opposite actions within one demonstration."""

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

import demo_twins  # noqa: E402


def path(zs, grip_cmd, opening=0.02):
    """States and actions of a vertical path through heights `zs` (the action is the next step)."""
    zs = np.asarray(zs, float)
    state = np.zeros((len(zs), 7))
    state[:, 0], state[:, 2], state[:, 6] = 0.4, zs, opening
    action = np.zeros((len(zs), 7))
    action[:-1, 2] = np.diff(zs)
    action[:, 6] = grip_cmd
    return state, action


def test_up_then_down_over_the_same_spot_has_twins_and_a_lift_has_none():
    up = np.linspace(0.10, 0.18, 9)
    state, action = path(np.concatenate([up, up[::-1][1:]]), 0.0)
    z, grip = demo_twins.episode_twins(state, action, 0.01, 0.005, 0.003)
    assert z[:7].all() and z[10:15].all()  # every height passed twice is passed both ways
    assert not grip.any()
    state, action = path(up, 0.0)
    z, grip = demo_twins.episode_twins(state, action, 0.01, 0.005, 0.003)
    assert not z.any() and not grip.any()


def test_the_other_gripper_command_in_the_same_state_is_a_twin_but_not_beside_itself():
    zs = np.full(12, 0.1)
    state, action = path(zs, np.r_[np.zeros(6), np.ones(6)])
    z, grip = demo_twins.episode_twins(state, action, 0.01, 0.005, 0.003)
    assert not z.any()  # standing still is no z command
    assert grip[:3].all() and grip[-3:].all()
    state, action = path(zs, np.r_[np.zeros(6), np.ones(6)], opening=0.0)
    state[6:, 6] = 0.08  # the fingers opened: another state
    assert not demo_twins.episode_twins(state, action, 0.01, 0.005, 0.003)[1].any()


def test_the_previous_command_removes_the_way_up_and_down_but_not_the_grasps_decision():
    up = np.linspace(0.10, 0.18, 9)
    state, action = path(np.concatenate([up, up[::-1][1:]]), 0.0)
    z, _ = demo_twins.episode_twins(state, action, 0.01, 0.005, 0.003, same_previous=True)
    assert not z.any()  # on the way up the last command was up, on the way down it was down
    state, action = path(np.full(12, 0.1), np.r_[np.zeros(6), np.ones(6)])
    _, grip = demo_twins.episode_twins(state, action, 0.01, 0.005, 0.003, same_previous=True)
    assert grip[1:4].all()  # still closed after closed, or the first open after closed: a decision
    assert not grip[7:].any()  # open after open: every closed frame followed a closed one


def test_a_frame_a_second_back_tells_the_lift_from_the_set_down():
    # place's shape: open descent onto the object, close, up, straight back down, open
    zs = np.r_[np.linspace(0.20, 0.10, 6), [0.10, 0.10], np.linspace(0.11, 0.18, 8), np.linspace(0.17, 0.10, 8)]
    grip = np.r_[np.ones(6), np.zeros(len(zs) - 7), 1.0]
    state, action = path(zs, grip)
    state[:7, 6] = 0.08  # open until the close
    z, g = demo_twins.episode_twins(state, action, 0.01, 0.005, 0.003)
    assert z.sum() >= 8 and g[-1]  # one frame: the way up and down, and the release, have twins
    z, g = demo_twins.episode_twins(state, action, 0.01, 0.005, 0.003, history=10)
    assert not z.any() and not g.any()  # ten steps back: open and low on the way up, closed on the way down


def test_skill_table_reads_a_dataset_and_refuses_a_folder_that_is_not_one(tmp_path):
    with pytest.raises(SystemExit, match="seawave_episodes.jsonl"):
        demo_twins.skill_table(tmp_path, 0.01, 0.005, 0.003)
    (tmp_path / "data" / "chunk-000").mkdir(parents=True)
    (tmp_path / "meta").mkdir()
    up = np.linspace(0.10, 0.18, 9)
    rows = []
    for ep, zs in enumerate([np.concatenate([up, up[::-1][1:]]), up]):
        state, action = path(zs, 0.0)
        rows += [{"observation.state": s.astype(np.float32), "action": a.astype(np.float32), "episode_index": ep}
                 for s, a in zip(state, action)]
    pd.DataFrame(rows).to_parquet(tmp_path / "data" / "chunk-000" / "file-000.parquet")
    (tmp_path / "meta" / "seawave_episodes.jsonl").write_text(
        "\n".join(json.dumps({"episode_index": i, "skill": s}) for i, s in enumerate(["place", "pick"])))
    table = demo_twins.skill_table(tmp_path, 0.01, 0.005, 0.003)
    assert table["pick"]["z"] == 0 and table["pick"]["episodes_with"] == 0
    assert table["place"]["z"] >= 12 and table["place"]["episodes_with"] == 1
