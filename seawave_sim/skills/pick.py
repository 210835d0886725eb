"""Pick: grasp the target and lift it.

Paper: the target's lowest point >= 10 cm above the table. Clean: and it is held by the gripper
(not flung), nothing else disturbed.
"""

from __future__ import annotations

from seawave_sim.skills.base import Skill, Waypoint, above, grip_waypoint, lift_height, object_grasp, unmet

LIFT_CLEARANCE = 0.10  # m, the paper's success condition


class Pick(Skill):
    name = "pick"
    verb = "pick"

    def paper_success(self, sim, target, reference) -> bool:
        return bool(sim.object_bottom_z(target) - sim.table_z >= LIFT_CLEARANCE)

    def target_faults(self, sim, target, reference):
        return unmet(held_by_the_gripper=sim.touching(target, "gripper"))

    def expert_plan(self, sim, target, reference):
        grasp, yaw = object_grasp(sim, target)
        safe = lift_height(sim, target)
        yield Waypoint(above(grasp, safe), yaw, 1.0, tol=0.02)
        yield Waypoint(grasp, yaw, 1.0, tol=0.006, hold=1)
        yield grip_waypoint(grasp, yaw, 0.0)
        yield Waypoint(above(grasp, sim.table_z + sim.dims[target][2] + 0.16), yaw, 0.0, tol=0.015, hold=3)
