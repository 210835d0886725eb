"""Open door / close door on the hinged cabinet.

Both skills start with the door ajar (30-60 degrees, see scene_gen.DOOR_START_DEG), so the door's
state does not tell a policy which of the two it was asked. Paper: open when the hinge is past
80 degrees, closed below 10. Clean: and the door was moved by its handle (it turned no more than
10 degrees in all while the handle was not held between both fingers: a sweep that bats the door
shut from wherever cabinets usually stand is not closing it), it went the asked way (never more
than 10 degrees the other way first), nothing else disturbed. The expert grasps the vertical bar
handle from above and carries it around the hinge axis.
"""

from __future__ import annotations

import numpy as np

from seawave_sim.builder import CABINET, HANDLE
from seawave_sim.control import rot_z
from seawave_sim.skills.base import Skill, Waypoint, grip_waypoint, unmet

OPEN_DEG, CLOSED_DEG = 80.0, 10.0
WRONG_WAY_DEG = 10.0  # how far the door may first move away from the asked state
FREE_SWING_DEG = 10.0  # how far the door may turn in all while its handle is not held
LEAD_DEG = 10.0  # how far ahead of the door's actual angle the expert aims


def on_door(sim, local_xy, theta: float, z: float) -> np.ndarray:
    """World point of a door-frame (x, y) when the door is open by theta (rad)."""
    p = rot_z(-theta) @ np.array([local_xy[0], local_xy[1], 0.0])
    return sim.data.xpos[sim.model.body("door").id] + np.array([p[0], p[1], z])


def handle_local():
    return (-CABINET["door_t"] / 2 - HANDLE["standoff"], -CABINET["width"] + HANDLE["from_edge"])


def handle_held(sim) -> bool:
    """Both fingers touch the door's handle (the bar or its standoff)."""
    m, d = sim.model, sim.data
    if d.ncon == 0:
        return False
    handle = {m.geom("door_handle").id, m.geom("door_handle_foot").id}
    g = d.contact.geom[: d.ncon]
    bodies = m.geom_bodyid[g]
    touching = set()
    for (g1, g2), (b1, b2) in zip(g.tolist(), bodies.tolist()):
        if g1 in handle:
            touching.add(b2)
        if g2 in handle:
            touching.add(b1)
    return set(sim.fingers) <= touching


def grasp_yaw(theta: float) -> float:
    return np.pi / 2 - theta  # fingers close along the door's normal


class _Door(Skill):
    needs_target = False
    needs_door = True
    goal_deg = 0.0
    sign = 1.0  # +1: the asked way is opening

    def evaluate(self, sim, target, reference):
        # the door's history, sampled every control step: its extreme angles, and how far it
        # turned while its handle was not held
        st, a = sim.skill_state, sim.door_angle()
        st["door_min"], st["door_max"] = min(st.get("door_min", a), a), max(st.get("door_max", a), a)
        if not handle_held(sim):
            st["free_deg"] = st.get("free_deg", 0.0) + abs(a - st.get("door_prev", sim.initial_door_angle))
        st["door_prev"] = a
        return super().evaluate(sim, target, reference)

    def target_faults(self, sim, target, reference):
        st, a0 = sim.skill_state, sim.initial_door_angle
        wrong = a0 - st.get("door_min", a0) if self.sign > 0 else st.get("door_max", a0) - a0
        return unmet(moved_by_the_handle=st.get("free_deg", 0.0) <= FREE_SWING_DEG,
                     went_the_asked_way=wrong <= WRONG_WAY_DEG)

    def expert_plan(self, sim, target, reference):
        # One finger in front of the bar and one between bar and door, so the pull is caged
        # rather than held by friction. Opened only half way the inner finger fits in the gap;
        # the grasp is high enough for the palm to clear the top of the door.
        z = CABINET["height"] - HANDLE["top_gap"] - 0.032
        half_open = 0.5
        hl = handle_local()
        th = np.radians(sim.door_angle())
        yield Waypoint(on_door(sim, hl, th, z + 0.1), grasp_yaw(th), half_open, tol=0.015)
        yield Waypoint(on_door(sim, hl, th, z), grasp_yaw(th), half_open, tol=0.005, hold=1, speed=0.5)
        yield grip_waypoint(on_door(sim, hl, th, z), grasp_yaw(th), 0.0)
        sign = 1.0 if self.goal_deg > sim.door_angle() else -1.0
        for _ in range(40):  # closed loop on the hinge angle
            now = sim.door_angle()
            if sign * (self.goal_deg - now) <= 0:
                break
            th = np.radians(now + sign * LEAD_DEG)
            yield Waypoint(on_door(sim, hl, th, z), grasp_yaw(th), 0.0, tol=0.01, speed=0.6, timeout=3)
        th = np.radians(sim.door_angle())
        yield grip_waypoint(on_door(sim, hl, th, z), grasp_yaw(th), half_open, tol=0.03)
        yield Waypoint(on_door(sim, hl, th, z + 0.08), grasp_yaw(th), half_open, tol=0.02, timeout=10)


class OpenDoor(_Door):
    name = "open_door"
    verb = "open door"
    goal_deg = 95.0

    def paper_success(self, sim, target, reference) -> bool:
        return bool(sim.door_angle() > OPEN_DEG)


class CloseDoor(_Door):
    name = "close_door"
    verb = "close door"
    goal_deg = 2.0
    sign = -1.0

    def paper_success(self, sim, target, reference) -> bool:
        return bool(sim.door_angle() < CLOSED_DEG)
