"""The gymnasium env: API conformance, observation layout, failure handling, solvability."""

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from seawave_sim.env import SeaWaveEnv
from seawave_sim.policies import RandomPolicy, ScriptedExpert
from seawave_sim.scene import SKILLS


def test_gymnasium_env_checker_passes():
    env = SeaWaveEnv(level=2, image_size=64, episode_length=10)
    check_env(env, skip_render_check=False)
    env.close()


def test_observation_layout_and_task():
    env = SeaWaveEnv(level=1, image_size=96, wrist_camera=True, skills=["pick"])
    obs, info = env.reset(seed=0)
    assert obs["pixels"]["front"].shape == (96, 96, 3) and obs["pixels"]["front"].dtype == np.uint8
    assert obs["pixels"]["wrist"].shape == (96, 96, 3)
    assert obs["agent_pos"].shape == (7,) and obs["agent_pos"].dtype == np.float32
    assert obs["agent_pos"][6] == pytest.approx(0.08, abs=2e-3)  # gripper starts open
    assert env.task == env.task_description and env.task.startswith("pick ")
    assert info["is_success"] is False
    assert env.render().shape == (96, 96, 3)
    env.close()


def test_zero_action_holds_the_arm_still():
    env = SeaWaveEnv(level=1, image_size=32, skills=["pick"])
    obs, _ = env.reset(seed=1)
    for _ in range(10):
        obs2, *_ = env.step(np.array([0, 0, 0, 0, 0, 0, 1], dtype=np.float32))
    np.testing.assert_allclose(obs2["agent_pos"][:3], obs["agent_pos"][:3], atol=2e-3)
    env.close()


def test_delta_action_moves_the_tcp_in_the_base_frame():
    env = SeaWaveEnv(level=1, image_size=32, skills=["pick"])
    obs, _ = env.reset(seed=1)
    for _ in range(5):
        obs2, *_ = env.step(np.array([0.02, -0.01, 0.0, 0, 0, 0.1, 1], dtype=np.float32))
    d = obs2["agent_pos"] - obs["agent_pos"]
    assert d[0] == pytest.approx(0.10, abs=0.015) and d[1] == pytest.approx(-0.05, abs=0.015)
    assert abs(d[2]) < 0.01 and d[5] == pytest.approx(0.5, abs=0.08)
    env.close()


def test_time_limit_truncates():
    env = SeaWaveEnv(level=1, image_size=32, episode_length=3, skills=["pick"])
    env.reset(seed=0)
    flags = [env.step(env.action_space.sample() * 0)[3] for _ in range(3)]
    assert flags == [False, False, True]
    env.close()


def test_physics_blow_up_ends_the_episode_as_flagged_failure():
    env = SeaWaveEnv(level=1, image_size=32, skills=["pick"])
    env.reset(seed=0)
    env.sim.data.qvel[:] = 1e12  # an impossible state: MuJoCo's integrator cannot cope
    obs, reward, terminated, truncated, info = env.step(np.zeros(7, dtype=np.float32))
    assert terminated and not info["is_success"] and reward == 0.0
    assert "physics_error" in info
    obs, *_ , info = env.step(np.full(7, np.nan, dtype=np.float32))
    assert info["physics_error"] == "non-finite action"
    env.close()


def test_random_policy_runs_and_rarely_succeeds():
    env = SeaWaveEnv(level=1, image_size=32, episode_length=20, skills=["pick"])
    policy = RandomPolicy(env.action_space, seed=0)
    obs, _ = env.reset(seed=0)
    for _ in range(20):
        obs, r, term, trunc, info = env.step(policy.act(obs))
        assert env.action_space.contains(policy.act(obs))
        if term or trunc:
            break
    assert not info["is_success"]
    env.close()


@pytest.mark.parametrize("skill", SKILLS)
def test_scripted_expert_solves_each_skill(skill):
    env = SeaWaveEnv(level=2, image_size=32, skills=[skill])
    wins = 0
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        expert = ScriptedExpert(env)
        for _ in range(env._max_episode_steps):
            obs, r, term, trunc, info = env.step(expert.act(obs))
            if term or trunc:
                break
        wins += info["is_success"]
    assert wins == 3
    env.close()


def test_the_installed_mujoco_is_the_pinned_release():
    """Outcomes move between MuJoCo releases (4.1.0 turns a blind level-3 episode into a success), so
    the suite and every published number assume the release pyproject.toml pins."""
    import re
    from pathlib import Path

    import mujoco

    pin = re.search(r'"mujoco==([^"]+)"', (Path(__file__).parents[1] / "pyproject.toml").read_text())
    assert pin, "pyproject.toml must pin mujoco exactly"
    assert mujoco.__version__ == pin.group(1), f"installed mujoco {mujoco.__version__}, pinned {pin.group(1)}"


def test_the_constraints_agree_with_pyproject_and_make_installs_with_them():
    """constraints.txt fixes every version `make` installs; an exact pin in pyproject.toml that it
    contradicts would make the install fail, and a Makefile that skips it would let CI drift."""
    import re
    from pathlib import Path

    root = Path(__file__).parents[1]
    constraints = dict(re.findall(r"^([A-Za-z0-9_.-]+)==(\S+)$", (root / "constraints.txt").read_text(), re.M))
    pins = re.findall(r'"([A-Za-z0-9_.-]+)==([^"]+)"', (root / "pyproject.toml").read_text())
    assert pins and constraints
    for name, version in pins:
        assert constraints.get(name) == version, f"pyproject pins {name}=={version}, constraints.txt {constraints.get(name)}"
    assert "-c constraints.txt" in (root / "Makefile").read_text()
