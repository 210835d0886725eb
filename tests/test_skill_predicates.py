"""Each skill's success predicates on physics states: the paper's target-only condition, and clean
success (exclusive target conditions, nothing else disturbed), true and false."""

import mujoco
import numpy as np
import pytest
from helpers import quat_about_x, set_pose, sim_with

from seawave_sim.builder import FLOOR_Z
from seawave_sim.skills import get_skill

Z0 = 0.0005  # objects rest on table_00 (top_z = 0) at their base
QUAT_FORWARD = (np.cos(np.pi / 4), 0.0, np.sin(np.pi / 4), 0.0)  # body z turned onto +x: lying, top away


@pytest.fixture
def two():
    s = sim_with([("SpringWater", 0.45, -0.1, 0.0), ("Apple", 0.55, 0.15, 0.0)])
    yield s
    s.close()


def outcome(skill, sim, target, reference=None):
    return get_skill(skill).evaluate(sim, target, reference)


def test_pick_needs_the_lift_and_for_clean_the_grip(two):
    assert not outcome("pick", two, 0).paper
    set_pose(two, 0, (0.45, -0.1, 0.12))  # base 12 cm above the table, nothing holding it
    o = outcome("pick", two, 0)
    assert o.paper and not o.clean and o.target_faults == ("held by the gripper",)
    set_pose(two, 0, (0.45, -0.1, 0.05))
    assert not outcome("pick", two, 0).paper


def test_place_needs_a_lift_first(two):
    place = get_skill("place")
    place.setup(two, 0, None)
    two.record_initial_state()
    set_pose(two, 0, (0.45, -0.1, Z0), settle=0.3)
    assert not outcome("place", two, 0).paper  # never lifted: standing where it stood is not placing
    two.skill_state["max_lift"] = 0.08  # it was lifted 8 cm (the monitor records this on substeps)
    o = outcome("place", two, 0)
    assert o.paper and o.clean
    set_pose(two, 0, (0.45, -0.1, 0.033), quat_about_x(np.pi / 2), settle=0.3)
    assert not outcome("place", two, 0).paper  # lying on its side


def test_place_drop_is_seen_between_control_steps(two):
    place = get_skill("place")
    place.setup(two, 0, None)
    two.record_initial_state()
    set_pose(two, 0, (0.45, -0.1, 0.04))  # let go 4 cm up: it lands within one 0.1 s control step
    two.step_physics(two.n_substeps)
    assert two.touching(0, "table")  # a check at the control rate would only see it standing
    assert two.skill_state["dropped"]
    two.skill_state["max_lift"] = 0.08  # even after a proper lift
    two.settle(0.4)
    assert place.upright(two, 0) and two.touching(0, "table")  # it even landed upright ...
    assert not outcome("place", two, 0).paper  # ... but was dropped, not placed


def test_move_near_needs_a_carry_for_clean(two):
    assert not outcome("move_near", two, 0, 1).paper  # not moved
    set_pose(two, 0, (0.55, 0.15 - 0.12, Z0), settle=0.2)  # beside B: gap 12 - 3.2 - 3.4 < 10 cm
    o = outcome("move_near", two, 0, 1)
    assert o.paper and not o.clean and o.target_faults == ("carried",)  # shoved there, never lifted
    two.skill_state["max_lift"] = 0.05
    assert outcome("move_near", two, 0, 1).clean
    set_pose(two, 0, (0.35, -0.25, Z0), settle=0.2)  # moved, but far from B
    assert not outcome("move_near", two, 0, 1).paper


@pytest.mark.parametrize(
    "skill,offset,paper,clean",
    [
        ("push_front", (0.12, 0.0), True, True),
        ("push_front", (0.12, 0.07), True, False),  # a diagonal shove is not a push forward
        ("push_front", (0.05, 0.0), False, False),
        ("push_front", (-0.12, 0.0), False, False),
        ("push_aside", (0.0, 0.12), True, True),
        ("push_aside", (0.0, -0.12), True, True),
        ("push_aside", (0.07, -0.12), True, False),
        ("push_aside", (0.0, 0.05), False, False),
        ("push_aside", (0.12, 0.0), False, False),
    ],
)
def test_pushes(skill, offset, paper, clean):
    s = sim_with([("RubikCube", 0.45, -0.1, 0.0), ("Apple", 0.35, 0.2, 0.0)])
    try:
        set_pose(s, 0, (0.45 + offset[0], -0.1 + offset[1], Z0), settle=0.2)
        o = outcome(skill, s, 0)
        assert (o.paper, o.clean) == (paper, clean)
    finally:
        s.close()


def test_a_push_must_leave_it_standing_on_the_table(two):
    set_pose(two, 0, (0.57, -0.1, 0.033), quat_about_x(np.pi / 2), settle=0.3)  # 12 cm on, but toppled
    o = outcome("push_front", two, 0)
    assert o.paper and not o.clean and "standing as it stood" in o.target_faults
    set_pose(two, 0, (0.57, -0.1, FLOOR_Z + 0.001), settle=0.2)  # 12 cm on, on the floor
    o = outcome("push_front", two, 0)
    assert not o.clean and "on the table top" in o.target_faults


def test_knock_over_counts_a_forward_topple_on_the_table_only(two):
    assert not outcome("knock_over", two, 0).paper
    set_pose(two, 0, (0.45, -0.1, 0.033), QUAT_FORWARD, settle=0.3)
    o = outcome("knock_over", two, 0)
    assert o.paper and o.clean, o
    set_pose(two, 0, (0.45, -0.1, 0.033), quat_about_x(np.pi / 2), settle=0.3)  # toppled sideways
    o = outcome("knock_over", two, 0)
    assert o.paper and not o.clean and "toppled away from the robot" in o.target_faults
    set_pose(two, 0, (0.45, -0.1, 0.30), QUAT_FORWARD)
    assert not outcome("knock_over", two, 0).paper  # tilted but in the air
    set_pose(two, 0, (0.45, -0.1, FLOOR_Z + 0.033), QUAT_FORWARD)
    assert not outcome("knock_over", two, 0).paper  # lying on the floor


@pytest.mark.parametrize("deg,open_ok,closed_ok", [(85, True, False), (45, False, False), (5, False, True)])
def test_door_angles(deg, open_ok, closed_ok):
    s = sim_with([], door=(0.6, 0.08, np.radians(deg)))
    try:
        assert abs(s.door_angle() - deg) < 1.0  # physics kept the door where it was set
        assert outcome("open_door", s, None).paper is open_ok and outcome("open_door", s, None).clean is open_ok
        assert outcome("close_door", s, None).paper is closed_ok
    finally:
        s.close()


def test_a_door_swung_without_its_handle_is_not_opened_or_closed():
    s = sim_with([], door=(0.6, 0.0, np.radians(45)))
    try:
        for skill, deg in (("open_door", 85), ("close_door", 5)):
            s.skill_state.clear()
            assert not outcome(skill, s, None).paper
            s.data.qpos[s.door_qadr] = np.radians(deg)  # batted there: no finger on the handle
            mujoco.mj_forward(s.model, s.data)
            o = outcome(skill, s, None)
            assert o.paper and not o.clean and "moved by the handle" in o.target_faults
    finally:
        s.close()


# -- nothing else disturbed: states the scripted expert reached, then a distractor spoiled ------
SCENES = {  # target first; the distractor to disturb (a can: it can be knocked over) last
    "pick": [("RubikCube", 0.45, 0.05, 0.3), ("Yogurt", 0.42, -0.18, 0.0)],
    "place": [("RubikCube", 0.45, 0.05, 0.3), ("Yogurt", 0.42, -0.18, 0.0)],
    "move_near": [("RubikCube", 0.40, 0.15, 0.0), ("Mug", 0.55, -0.12, 1.0), ("Yogurt", 0.36, -0.15, 0.0)],
    "push_front": [("RubikCube", 0.45, 0.05, 0.0), ("Yogurt", 0.40, -0.20, 0.0)],
    "push_aside": [("RubikCube", 0.45, 0.05, 0.0), ("Yogurt", 0.60, -0.15, 0.0)],
    "knock_over": [("SpringWater", 0.48, 0.0, 0.0), ("Yogurt", 0.40, -0.20, 0.0)],
    "open_door": [("Yogurt", 0.38, -0.22, 0.0)],
    "close_door": [("Yogurt", 0.38, -0.22, 0.0)],
}


def _expert_success_state(skill):
    from seawave_sim.env import SeaWaveEnv
    from seawave_sim.policies import ScriptedExpert
    from seawave_sim.scene import Camera, DoorPlacement, EpisodeSpec, ObjectPlacement, SceneSpec

    door = DoorPlacement(0.62, 0.05, np.radians(45)) if "door" in skill else None
    objs = tuple(ObjectPlacement(*o) for o in SCENES[skill])
    target = None if door else objs[0].name
    spec = EpisodeSpec(level=2, skill=skill, target=target, reference=objs[1].name if skill == "move_near" else None,
                       instruction=skill, scene=SceneSpec(table="table_00", objects=objs, door=door, camera=Camera(16, 16)))
    env = SeaWaveEnv(level=2, image_size=16, episode_specs=[spec])
    obs, _ = env.reset(options={"episode_spec": spec})
    expert = ScriptedExpert(env)
    for _ in range(100):
        obs, _, term, trunc, info = env.step(expert.act(obs))
        if term or trunc:
            break
    return env, info


@pytest.mark.parametrize("skill", list(SCENES))
def test_a_knocked_shoved_or_lifted_distractor_spoils_clean_success(skill):
    env, info = _expert_success_state(skill)
    try:
        assert info["is_success"] and info["paper_success"], env.episode_record
        sim, t, r = env.sim, env.target_index, env.reference_index
        d = len(SCENES[skill]) - 1
        p = sim.object_pos(d)
        quat = sim.data.qpos[sim.qadr[d] + 3: sim.qadr[d] + 7].copy()
        spoilers = {"knocked": ((p[0], p[1], 0.034), quat_about_x(np.pi / 2)),
                    "shoved": ((p[0] + 0.05, p[1], p[2]), quat),
                    "lifted": ((p[0], p[1], p[2] + 0.08), quat)}
        for how, (pos, q) in spoilers.items():
            qpos = sim.data.qpos.copy()
            set_pose(sim, d, pos, q)
            o = env.skill.evaluate(sim, t, r)
            assert o.paper and not o.clean and o.disturbed, (skill, how, o)
            sim.data.qpos[:] = qpos  # put it back: clean again
            mujoco.mj_forward(sim.model, sim.data)
        if skill == "move_near":  # B counts as not-to-be-disturbed too
            set_pose(sim, r, sim.object_pos(r) + np.array([0.05, 0.0, 0.0]))
            assert not env.skill.evaluate(sim, t, r).clean
    finally:
        env.close()
