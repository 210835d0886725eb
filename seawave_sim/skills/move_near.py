"""Move A near B: grasp A, carry it next to B and release it there.

Paper: A moved at least 3 cm from where it started and ends, released and on the table, with a
gap of less than 10 cm between A and B (horizontal centre distance minus both footprint radii,
so that large objects can satisfy it too). Clean: and A was carried (its lowest point rose at
least 3 cm above the table on the way: a sweep that shoves A along until it happens to stop by
B is not moving it near B) and is at rest, and B and every other object are undisturbed.
The expert sets A down on the side of B with the most free table around it.
"""

from __future__ import annotations

import numpy as np

from seawave_sim.skills.base import (REST_SPEED, Skill, Waypoint, _palm_clearance, above, grip_waypoint, lift_height,
                                     object_grasp, tallest, unmet)

NEAR_GAP = 0.10
MIN_MOVE = 0.03
MIN_CARRY = 0.03  # m: A's lowest point must have risen this far above the table


def footprint_radius(sim, i: int) -> float:
    lx, ly, _ = sim.dims[i]
    return 0.5 * float(np.hypot(lx, ly))


def gap(sim, a: int, b: int) -> float:
    d = np.linalg.norm(sim.object_pos(a)[:2] - sim.object_pos(b)[:2])
    return float(d - footprint_radius(sim, a) - footprint_radius(sim, b))


def drop_spot(sim, a: int, b: int, yaw: float, z: float) -> np.ndarray:
    """Where to set A down: 3 cm from B, on the side with the most room from the other objects and
    where the palm (at grasp yaw `yaw`, TCP height `z`) clears B and everything tall (ties: toward
    A's start), inside the workspace."""
    from seawave_sim.tables import WORKSPACE_X, WORKSPACE_Y

    a0, pb = sim.initial_object_pos[a][:2], sim.object_pos(b)[:2]
    d = footprint_radius(sim, a) + footprint_radius(sim, b) + 0.03
    toward = np.arctan2(*(a0 - pb)[::-1])
    others = [j for j in range(len(sim.body_ids)) if j not in (a, b)]

    def room(t: float) -> float:
        p = pb + d * np.array([np.cos(t), np.sin(t)])
        if not (WORKSPACE_X[0] <= p[0] <= WORKSPACE_X[1] and abs(p[1]) <= WORKSPACE_Y[1]):
            return -1.0
        free = min((np.linalg.norm(p - sim.object_pos(j)[:2]) - footprint_radius(sim, j) for j in others), default=1.0)
        palm = _palm_clearance(sim, a, p, yaw, z)
        return min(free, 0.15, palm + 0.05) - 0.01 * abs(np.angle(np.exp(1j * (t - toward))))

    t = max((toward + k * np.pi / 8 for k in range(16)), key=room)
    return pb + d * np.array([np.cos(t), np.sin(t)])


class MoveNear(Skill):
    name = "move_near"
    verb = "move"
    needs_reference = True

    def paper_success(self, sim, target, reference) -> bool:
        h = sim.object_bottom_z(target) - sim.table_z
        st = sim.skill_state  # how high A has been carried (the env checks every control step)
        st["max_lift"] = max(st.get("max_lift", 0.0), h)
        moved = np.linalg.norm(sim.object_pos(target)[:2] - sim.initial_object_pos[target][:2])
        return bool(
            moved >= MIN_MOVE
            and gap(sim, target, reference) < NEAR_GAP
            and not sim.touching(target, "gripper")
            and sim.on_table(target)
        )

    def target_faults(self, sim, target, reference):
        return unmet(carried=sim.skill_state.get("max_lift", 0.0) >= MIN_CARRY,
                     at_rest=sim.object_speed(target) < REST_SPEED)

    def expert_plan(self, sim, target, reference):
        grasp, yaw = object_grasp(sim, target)
        # carried, A hangs (grasp height) below the TCP: keep its base 4 cm above every other object
        safe = max(lift_height(sim, target), sim.table_z + tallest(sim, exclude=(target,)) + (grasp[2] - sim.table_z) + 0.04)
        yield Waypoint(above(grasp, safe), yaw, 1.0, tol=0.02)
        yield Waypoint(grasp, yaw, 1.0, tol=0.006, hold=1)
        yield grip_waypoint(grasp, yaw, 0.0)
        yield Waypoint(above(grasp, safe), yaw, 0.0, tol=0.02)
        held_z = grasp[2]  # keep the grasp height relative to the table when lowering
        spot = drop_spot(sim, target, reference, yaw, held_z + 0.006)
        yield Waypoint(np.array([spot[0], spot[1], safe]), yaw, 0.0, tol=0.015)
        yield Waypoint(np.array([spot[0], spot[1], held_z + 0.006]), yaw, 0.0, tol=0.008, speed=0.5)
        yield grip_waypoint(np.array([spot[0], spot[1], held_z + 0.006]), yaw, 1.0)
        yield Waypoint(np.array([spot[0], spot[1], safe]), yaw, 1.0, tol=0.02)
