"""Push front / push aside: push the target 10 cm forward (+x) or to the left or right (+-y).

Paper: displaced >= 10 cm in the asked direction. Clean: and little movement across it (<= 5 cm,
so one diagonal shove cannot count as both), still standing as it stood, on the table top and
not held between the fingers (carrying the object 17 cm up is not pushing it), nothing else
disturbed.

The expert closes the gripper, lowers it beside the object on the far side from the push
direction, and sweeps through the object's position at a low height so it slides, not tips.
push_aside's direction is away from the object beside the target (its guard), so that either
member of such a pair could be the one asked for (see seawave_sim/guards.py).
"""

from __future__ import annotations

import numpy as np

from seawave_sim.skills.base import Skill, Waypoint, above, lift_height, stands_as_placed, unmet
from seawave_sim.skills.move_near import footprint_radius

PUSH_DISTANCE = 0.10  # m, the paper's success condition
MAX_CROSS = 0.05  # m of drift across the push direction that clean success tolerates
SWEEP = 0.17  # how far past the contact point the expert pushes
PUSH_STANDOFF = 0.025  # m between the object's side and the finger centres before the sweep
BAND_MARGIN = 0.05  # m: objects whose bounding circles come this close in x share a push_aside band


def aside_direction(xy: np.ndarray, radii, target: int) -> float:
    """The push_aside direction (+1 or -1 along y) a scene asks for: away from the nearest object
    standing beside the target in its band (the guard, on the pusher's side), else away from the
    nearer table edge. A pure function of the layout, shared by the scene generator and the expert."""
    p, r = xy[target], radii[target]
    nearest = {1.0: np.inf, -1.0: np.inf}
    for j, q in enumerate(xy):
        if j != target and abs(q[0] - p[0]) < r + radii[j] + BAND_MARGIN:
            side = 1.0 if q[1] > p[1] else -1.0
            nearest[side] = min(nearest[side], abs(q[1] - p[1]))
    if nearest[1.0] != nearest[-1.0]:
        return -1.0 if nearest[1.0] < nearest[-1.0] else 1.0
    return -1.0 if p[1] > 0 else 1.0


class _Push(Skill):
    axis = 0  # the paper's push axis in the table plane (0 = x, 1 = y)

    def direction(self, sim, target) -> np.ndarray:
        raise NotImplementedError

    def displacement(self, sim, target) -> np.ndarray:
        return sim.object_pos(target)[:2] - sim.initial_object_pos[target][:2]

    def target_faults(self, sim, target, reference):
        d = self.displacement(sim, target)
        return unmet(little_drift_across=abs(d[1 - self.axis]) <= MAX_CROSS,
                     standing_as_it_stood=stands_as_placed(sim, target), on_the_table_top=sim.on_table(target),
                     not_held=not sim.grasped(target))

    def expert_plan(self, sim, target, reference):
        u = self.direction(sim, target)
        p = sim.object_pos(target)
        h = sim.dims[target][2]
        z = sim.table_z + float(np.clip(0.25 * h, 0.012, 0.03))  # low, so tall thin objects slide, not tip
        start = p[:2] - u * (footprint_radius(sim, target) + PUSH_STANDOFF)
        yaw = float(np.arctan2(u[1], u[0]))  # fingers side by side across the push direction
        safe = lift_height(sim, target)
        yield Waypoint(np.array([*start, safe]), yaw, 0.0, tol=0.02)
        yield Waypoint(np.array([*start, z]), yaw, 0.0, tol=0.008)
        end = p[:2] + u * (SWEEP - PUSH_STANDOFF)
        yield Waypoint(np.array([*end, z]), yaw, 0.0, tol=0.01, speed=0.35, timeout=60)
        yield Waypoint(above(np.array([*end, z]), safe), yaw, 0.0, tol=0.02)


class PushFront(_Push):
    name = "push_front"
    verb = "push forward"
    axis = 0

    def direction(self, sim, target):
        return np.array([1.0, 0.0])

    def paper_success(self, sim, target, reference) -> bool:
        return bool(self.displacement(sim, target)[0] >= PUSH_DISTANCE)

    def level1(self, target_name, reference_name=None) -> str:
        return f"push {target_name} forward"


class PushAside(_Push):
    name = "push_aside"
    verb = "push aside"
    axis = 1

    def direction(self, sim, target):
        # the generator's own inputs (spec positions, bounding radii), so both read the layout alike
        from seawave_sim.footprints import footprint

        objects = sim.spec.objects
        xy = np.array([[o.x, o.y] for o in objects])
        return np.array([0.0, aside_direction(xy, [footprint(o.name).bounding_radius for o in objects], target)])

    def paper_success(self, sim, target, reference) -> bool:
        return bool(abs(self.displacement(sim, target)[1]) >= PUSH_DISTANCE)

    def level1(self, target_name, reference_name=None) -> str:
        return f"push {target_name} aside"
