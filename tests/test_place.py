"""Place from the table, in full physics: the target starts standing among the other objects; it
must be lifted >= 5 cm and set back down upright. Letting go more than 3 cm up is a drop, seen on
physics substeps: releases from 1 and 3 cm succeed, from 5 and 7 cm fail."""

import numpy as np
import pytest

from seawave_sim.env import SeaWaveEnv
from seawave_sim.scene import Camera, EpisodeSpec, ObjectPlacement, SceneSpec
from seawave_sim.skills.base import Waypoint, WaypointExpert, above, lift_height, object_grasp

SPEC = EpisodeSpec(level=2, skill="place", target="RubikCube", instruction="place the cube",
                   scene=SceneSpec(table="table_00", objects=(ObjectPlacement("RubikCube", 0.45, 0.05, 0.4),
                                                              ObjectPlacement("Yogurt", 0.42, -0.2, 0.0)),
                               camera=Camera(16, 16)))


def release_from(height: float):
    """Grasp the cube, lift it 8 cm, lower it until its base is `height` above the table, let go."""
    def plan(sim, t):
        grasp, yaw = object_grasp(sim, t)
        yield Waypoint(above(grasp, lift_height(sim, t)), yaw, 1.0, tol=0.02)
        yield Waypoint(grasp, yaw, 1.0, tol=0.006, hold=1)
        yield Waypoint(grasp, yaw, 0.0, tol=0.02, hold=6, timeout=8)
        yield Waypoint(grasp + np.array([0, 0, 0.08]), yaw, 0.0, tol=0.01, hold=2)
        tcp, _ = sim.controller.tcp_pose()
        z = tcp[2] - (sim.object_bottom_z(t) - sim.table_z) + height
        yield Waypoint(above(tcp, z), yaw, 0.0, tol=0.002, hold=3, timeout=25, speed=0.3)
        yield Waypoint(above(tcp, z), yaw, 1.0, tol=0.02, hold=3, timeout=5)
        yield Waypoint(above(tcp, z + 0.1), yaw, 1.0, tol=0.02, hold=10, timeout=20)
    return plan


@pytest.fixture(scope="module")
def env():
    e = SeaWaveEnv(level=2, image_size=16, episode_specs=[SPEC])
    yield e
    e.close()


@pytest.mark.parametrize("cm,ok", [(1, True), (3, True), (5, False), (7, False)])
def test_release_height_decides_placed_or_dropped(env, cm, ok):
    env.reset(options={"episode_spec": SPEC})
    sim, t = env.sim, env.target_index
    expert = WaypointExpert(sim, release_from(cm / 100)(sim, t))
    held_at = []  # the base's height while still held, just before the release
    for _ in range(100):
        _, _, term, trunc, info = env.step(expert.act())
        if sim.touching(t, "gripper"):
            held_at.append(sim.object_bottom_z(t) - sim.table_z)
        if term or trunc or (expert.done and info["is_success"] is ok):
            break
    assert sim.skill_state["max_lift"] >= 0.05  # it was lifted
    assert env.skill.upright(sim, t) and sim.touching(t, "table")  # a cube lands upright either way
    assert abs(held_at[-1] - cm / 100) < 0.004, held_at[-3:]  # let go where it was asked to
    assert sim.skill_state["dropped"] is (not ok), (cm, held_at[-3:])
    assert info["is_success"] is ok and info["paper_success"] is ok


def test_expert_places_from_the_table_and_the_other_object_stays(env):
    from seawave_sim.policies import ScriptedExpert

    obs, _ = env.reset(options={"episode_spec": SPEC})
    start = env.sim.object_pos(1)
    expert = ScriptedExpert(env)
    for _ in range(100):
        obs, _, term, trunc, info = env.step(expert.act(obs))
        if term or trunc:
            break
    assert info["is_success"], env.episode_record
    assert np.linalg.norm(env.sim.object_pos(1)[:2] - start[:2]) < 0.005


@pytest.mark.parametrize("height", [0.17, 0.003])
def test_carrying_the_target_forward_is_not_pushing_it(env, height):
    """Held between the fingers and moved 12 cm forward, 17 cm up or sliding on the table: the
    paper's push_front condition holds, clean success does not."""
    from seawave_sim.skills import get_skill

    env.reset(options={"episode_spec": SPEC})
    sim, t = env.sim, env.target_index

    def carry():
        grasp, yaw = object_grasp(sim, t)
        yield Waypoint(above(grasp, lift_height(sim, t)), yaw, 1.0, tol=0.02)
        yield Waypoint(grasp, yaw, 1.0, tol=0.006, hold=1)
        yield Waypoint(grasp, yaw, 0.0, tol=0.02, hold=6, timeout=8)
        yield Waypoint(grasp + np.array([0, 0, height]), yaw, 0.0, tol=0.01, speed=0.4)
        yield Waypoint(grasp + np.array([0.14, 0, height]), yaw, 0.0, tol=0.01, hold=2, speed=0.4)

    expert = WaypointExpert(sim, carry())
    while not expert.done:
        env.step(expert.act())
    push = get_skill("push_front")
    o = push.evaluate(sim, t, None)
    assert sim.grasped(t) and push.displacement(sim, t)[0] >= 0.10
    assert o.paper and not o.clean and "not held" in o.target_faults, o


@pytest.mark.parametrize("skill", ["pick", "place"])
def test_expert_moves_on_as_soon_as_the_fingers_are_still(env, skill):
    """The fingers close within one control step; the expert waits GRIP_SETTLE steps and lifts. A
    longer wait is a run of near-identical frames (the same hand, opening and object) asking first for
    'wait' and then for 'lift', which only a timer tells apart."""
    import dataclasses

    from seawave_sim.policies import ScriptedExpert

    spec = dataclasses.replace(SPEC, skill=skill, instruction=f"{skill} the cube")
    obs, _ = env.reset(options={"episode_spec": spec})
    expert = ScriptedExpert(env)
    states, grips = [obs["agent_pos"].copy()], []
    for _ in range(100):
        a = expert.act(obs)
        obs, _, term, trunc, info = env.step(a)
        states.append(obs["agent_pos"].copy())
        grips.append(a[6])
        if term or trunc:
            break
    assert info["is_success"], env.episode_record
    s = np.array(states)
    closed = int(np.argmax(np.array(grips) < 0.5))  # the first command to close
    assert s[closed + 1, 6] < s[closed, 6] - 0.01  # the fingers closed on that step...
    assert np.abs(np.diff(s[closed + 1:closed + 4, 6])).max() < 0.002  # ...and then stay still
    lifted = closed + 1 + int(np.argmax(s[closed + 1:, 2] > s[closed + 1, 2] + 0.005))
    assert lifted - closed <= 3, (closed, lifted, s[closed:lifted + 1, [2, 6]])  # was 8 with a 6-step hold
