"""The motion-planning expert: pinocchio IK, the MuJoCo collision checker, OMPL RRTConnect, and
the planned expert driving skills through the 7-d action interface."""

import itertools
import time

import mujoco
import numpy as np
import pytest

from seawave_sim import robot
from seawave_sim.control import MAX_DPOS, MAX_DROT, ORIENTATION_REFERENCES, R_DOWN, rot_z
from seawave_sim.env import SeaWaveEnv
from seawave_sim.planning import (
    IKSolver,
    PlannedExpert,
    PlannerConfig,
    PlanningFailed,
    SceneCollisionChecker,
    plan_joint_path,
)
from seawave_sim.skills.base import Waypoint


@pytest.fixture(scope="module")
def env():
    e = SeaWaveEnv(level=1, skills=["pick"], image_size=32)
    e.reset(seed=2)
    yield e
    e.close()


def test_ik_reaches_a_pose_and_agrees_with_mujoco(env):
    ik = IKSolver()
    goal_p, goal_R = np.array([0.5, 0.15, 0.12]), rot_z(0.6) @ R_DOWN
    q = ik.solve(goal_p, goal_R, robot.Q_HOME)
    assert q is not None and np.all(q >= robot.Q_MIN - 1e-9) and np.all(q <= robot.Q_MAX + 1e-9)
    p, R = ik.fk(q)
    assert np.linalg.norm(p - goal_p) < 2e-3 and np.abs(R - goal_R).max() < 2e-2
    # the same joint angles in the simulator put MuJoCo's TCP site at the same place
    d = mujoco.MjData(env.sim.model)
    d.qpos[env.sim.controller.qadr] = q
    mujoco.mj_kinematics(env.sim.model, d)
    np.testing.assert_allclose(d.site_xpos[env.sim.model.site("tcp").id], p, atol=1e-6)


def test_ik_rejects_unreachable_poses():
    assert IKSolver().solve(np.array([1.6, 0.0, 0.3]), R_DOWN, robot.Q_HOME, restarts=2) is None


def test_collision_checker_sees_the_table_and_allows_start_contacts(env):
    ck = SceneCollisionChecker(env.sim)
    q_home = env.sim.data.qpos[ck.qadr].copy()
    assert ck.valid(q_home)
    obj = env.sim.object_pos(env.target_index)
    q_low = IKSolver().solve(np.array([obj[0] + 0.12, obj[1], env.sim.table_z - 0.03]), R_DOWN, q_home)
    assert q_low is not None and not ck.valid(q_low)  # fingers 3 cm inside the table top
    # the state of the simulation itself is untouched by checks
    np.testing.assert_allclose(env.sim.data.qpos[ck.qadr], q_home)


def test_rrt_connect_goes_around_an_obstacle_and_gives_up_in_time():
    q0, q1 = robot.Q_HOME.copy(), robot.Q_HOME.copy()
    q0[0], q1[0] = -1.0, 1.0

    def valid(q):  # a wall across joint 0's straight path, with a gap only at high joint 1
        return not (abs(q[0]) < 0.1 and q[1] < 0.5)

    def valid_with_margin(q):  # what the planner checks: the wall inflated by more than the
        return not (abs(q[0]) < 0.18 and q[1] < 0.58)  # ~0.05 rad motion-check resolution

    path = plan_joint_path(valid_with_margin, q0, q1, time_budget=2.0)
    assert path is not None and np.allclose(path[0], q0) and np.allclose(path[-1], q1)
    assert any(q[1] >= 0.5 for q in path)  # went through the gap
    fine = np.concatenate([np.linspace(a, b, 200) for a, b in itertools.pairwise(path)])
    assert all(valid(q) for q in fine)
    t = time.perf_counter()
    assert plan_joint_path(lambda q: abs(q[0]) > 0.1 or np.allclose(q, q0), q0, q1, time_budget=0.3) is None
    assert time.perf_counter() - t < 3.0


def test_the_same_seed_plans_the_same_path_whatever_was_planned_before():
    q0, q1 = robot.Q_HOME.copy(), robot.Q_HOME.copy()
    q0[0], q1[0] = -1.0, 1.0

    def valid(q):
        return not (abs(q[0]) < 0.18 and q[1] < 0.58)

    first = plan_joint_path(valid, q0, q1, seed=11)
    for other in (12, 13):  # other plans in between move OMPL's process-wide seed generator
        plan_joint_path(valid, q0, q1, seed=other)
    again = plan_joint_path(valid, q0, q1, seed=11)
    assert first is not None and np.array_equal(first, again)
    # RRTConnect is random: another seed gives another path (over a few seeds, at least one differs)
    others = [plan_joint_path(valid, q0, q1, seed=k) for k in (21, 22, 23)]
    assert any(p.shape != first.shape or not np.array_equal(p, first) for p in others)


def _rollout(env, expert, steps=100, tilts=None):
    """Actions and the last info; `tilts` collects the measured TCP's largest |roll|, |pitch| per step."""
    actions, info = [], {}
    for _ in range(steps):
        a = expert.act()
        actions.append(a)
        _, _, term, trunc, info = env.step(a)
        if tilts is not None:
            tilts.append(np.abs(env.sim.controller.state()[3:5]).max())
        if term or trunc:
            break
    return np.array(actions), info


@pytest.mark.parametrize("skill,seed", [("pick", 1), ("move_near", 2)])
def test_planned_expert_succeeds_within_the_action_limits(skill, seed):
    env = SeaWaveEnv(level=1, skills=[skill], image_size=32)
    env.reset(seed=seed)
    ex = PlannedExpert(env.sim, env.skill.expert_plan(env.sim, env.target_index, env.reference_index), env.target_index)
    actions, info = _rollout(env, ex)
    env.close()
    assert info["is_success"]
    assert ex.stats["segments_planned"] >= 1 and ex.stats["collision_checks"] > 0
    assert np.abs(actions[:, :3]).max() <= MAX_DPOS + 1e-6 and np.abs(actions[:, 3:6]).max() <= MAX_DROT + 1e-6


def test_commanded_orientation_reference_holds_roll_and_pitch_without_tracking_corrections():
    """With the rotation measured from the controller's target, a top-down pick commands no roll or
    pitch at all, and the arm still holds the gripper level (measured on the TCP) and picks."""
    runs = {}
    for ref in ORIENTATION_REFERENCES:
        env = SeaWaveEnv(level=1, skills=["pick"], image_size=32)
        env.reset(seed=1)
        plan = env.skill.expert_plan(env.sim, env.target_index, env.reference_index)
        ex = PlannedExpert(env.sim, plan, env.target_index, PlannerConfig(orientation_reference=ref))
        tilt = []
        actions, info = _rollout(env, ex, tilts=tilt)
        env.close()
        runs[ref] = (actions, info["is_success"], max(tilt))
    measured, commanded = runs["measured"], runs["commanded"]
    assert measured[1] and commanded[1]
    assert np.abs(measured[0][:, 3:5]).max() > 1e-3  # the tracking corrections this option removes
    assert np.abs(commanded[0][:, 3:5]).max() < 1e-9
    assert commanded[2] < 0.05  # rad: the gripper stays level without them
    with pytest.raises(ValueError, match="measured.*commanded"):
        PlannerConfig(orientation_reference="target")


def test_unreachable_or_unplannable_transit_fails_the_scene_instead_of_hanging(env, monkeypatch):
    def plan(pos):
        yield Waypoint(np.array(pos), 0.0, 1.0, tol=0.02)  # a loose-tolerance move: free-space transit

    with pytest.raises(PlanningFailed) as e:
        PlannedExpert(env.sim, plan([1.5, 0.0, 0.3]))
    assert e.value.reason == "ik"
    import seawave_sim.planning.expert as expert_mod

    monkeypatch.setattr(expert_mod, "plan_joint_path", lambda *a, **k: None)  # RRT out of time
    with pytest.raises(PlanningFailed) as e:
        PlannedExpert(env.sim, plan([0.45, 0.2, 0.3]))
    assert e.value.reason == "no_path"


def test_contact_waypoints_out_of_reach_are_driven_not_failed(env):
    def plan():  # a tight-tolerance (contact) move beyond reach: counted, then driven as far as it goes
        yield Waypoint(np.array([1.5, 0.0, 0.3]), 0.0, 1.0, tol=0.005, timeout=2)

    ex = PlannedExpert(env.sim, plan())
    assert ex.stats["unreachable_waypoints"] == 1
    a = ex.act()
    assert a[0] > 0 and not ex.done
