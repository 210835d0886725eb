"""--expert_noise: the expert's executed actions are pushed, its clean actions recorded, replay exact."""

import numpy as np
import pytest

from seawave_sim.datagen import GenerateConfig
from seawave_sim.datagen.expert_noise import PUSH_STEPS, ExpertNoise, executed_actions, from_record
from seawave_sim.datagen.generate import generate
from seawave_sim.datagen.replay import episode_records, replay_episode

SCALE = 0.03


def test_pushes_are_a_function_of_the_seed_and_move_only_the_position():
    noise = ExpertNoise(SCALE)
    a, b = noise.pushes(11, 100), noise.pushes(11, 100)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(noise.pushes(11, 37), a[:37])  # a shorter episode: a prefix
    assert not np.array_equal(noise.pushes(12, 100), a)
    assert not a[:, 3:].any()  # orientation and gripper are the expert's own
    pushed = np.linalg.norm(a[:, :3], axis=1)
    np.testing.assert_allclose(pushed[pushed > 0], SCALE, rtol=1e-5)
    assert 0.1 < (pushed > 0).mean() < 0.5
    runs = np.diff(np.flatnonzero(np.diff(np.r_[0, pushed > 0, 0])))[::2]  # pushed stretches (abutting pushes join)
    assert len(runs) >= 3 and not (runs[:-1] % PUSH_STEPS).any()  # the last may be cut by the episode end
    assert not ExpertNoise(0.0).pushes(11, 100).any()


def test_records_without_noise_replay_their_actions_and_unknown_noise_is_refused():
    actions = np.ones((5, 7), dtype=np.float32)
    np.testing.assert_array_equal(executed_actions({"episode_index": 0}, actions), actions)
    rec = {"episode_index": 3, "seed": 1, "expert_noise": {"scale": SCALE, "start_prob": 0.5, "push_steps": 3}}
    with pytest.raises(ValueError, match="episode 3 was pushed with"):
        from_record(rec)


@pytest.fixture(scope="module")
def pushed(tmp_path_factory):
    root = tmp_path_factory.mktemp("noise") / "ds"
    generate(GenerateConfig(repo_id="local/seawave_noise", root=str(root), num_episodes=1, skills=["pick"],
                            image_size=32, shard_size=1, expert_noise=SCALE, progress=False))
    return root


def _frames(root):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    frames = LeRobotDataset("local/seawave_noise", root=root).hf_dataset.with_format("numpy")
    return np.asarray(frames["action"]), np.asarray(frames["observation.state"])


def test_the_arm_follows_the_pushed_action_and_the_dataset_holds_the_clean_one(pushed):
    rec = episode_records(pushed)[0]
    assert rec["expert_noise"]["scale"] == SCALE
    actions, states = _frames(pushed)
    pushes = executed_actions(rec, actions) - actions
    moved = np.diff(states[:, :3], axis=0)  # the TCP's measured step after each action but the last
    k = np.flatnonzero(np.abs(pushes[:-1]).sum(1) > 0)
    assert len(k) >= 3
    # how far each pushed step took the TCP beyond the recorded (clean) command, along the push: the
    # arm lags its target and meets the object and the table, so not all of it, but most steps and a
    # good part (a recorded-only replay would give about 0)
    along = ((moved[k] - actions[k, :3]) * pushes[k, :3]).sum(1) / np.linalg.norm(pushes[k, :3], axis=1)
    assert (along > 0).mean() >= 0.75 and np.median(along) > 0.3 * SCALE, along


def test_a_pushed_episode_replays_exactly_and_only_with_its_pushes(pushed):
    from seawave_sim.datagen.env_state import replay_env_state

    r = replay_episode(pushed, 0, repo_id="local/seawave_noise")
    assert r.exact(), r
    rec = episode_records(pushed)[0]
    actions, states = _frames(pushed)
    labels = replay_env_state(rec["spec"], executed_actions(rec, actions), states)
    assert labels.shape == (len(actions), 8) and np.isfinite(labels).all()
    with pytest.raises(RuntimeError, match="departs from the recorded state"):
        replay_env_state(rec["spec"], actions, states)  # the recorded actions alone are another episode
