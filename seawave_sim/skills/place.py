"""Place: pick the target up off the table and set it back down standing upright.

The target starts standing on the table among the level's other objects. Paper: it was lifted
at least 5 cm (its lowest point, tracked on physics substeps) and then rests on the table,
upright (< 10 degrees, or upside down for shapes that look the same either way), released and
still, and it was set down rather than dropped: once it has been seen falling freely (touching
nothing) more than 3 cm above the table (3.5 cm: half a centimetre for where a gripper stops)
the episode cannot succeed. Clean: and nothing else
disturbed. The drop check runs every 10 ms of physics (see Simulation.monitor): sampling at the
10 Hz control rate missed releases from 5 and 7 cm.
"""

from __future__ import annotations

import numpy as np

from seawave_sim.skills.base import REST_SPEED, Skill, Waypoint, above, grip_waypoint, lift_height, object_grasp, unmet

MIN_LIFT = 0.05  # m the target's lowest point must have risen above the table
MAX_TILT_DEG = 10.0
# m: seen in free flight higher than this counts as dropped; a release "from 3 cm" passes with
# half a centimetre for where a gripper comes to rest, 5 cm fails
DROP_HEIGHT = 0.035
FALLING = 0.05  # m/s downward
HOLD_LIFT = 0.08  # m the expert lifts the target's base
# shapes that look and stand the same either way up: upside down is upright too
FLIP_SYMMETRIC = ("box", "cylinder", "sphere", "ellipsoid", "capsule")


class Place(Skill):
    name = "place"
    verb = "place"

    def setup(self, sim, target, reference) -> None:
        sim.skill_state.update(max_lift=0.0, dropped=False)
        body = sim.body_ids[target]
        com0 = float(sim.data.xipos[body][2])

        def monitor(s):  # every 10 ms of physics: lifts and drops last less than a control step
            st, com = s.skill_state, float(s.data.xipos[body][2])
            # the exact lowest point costs ~0.1 ms: only where it can matter (the lowest point is
            # below the centre of mass, and a held object's base rises as its centre does)
            if st["max_lift"] < MIN_LIFT and com - com0 > MIN_LIFT - 0.01:
                st["max_lift"] = max(st["max_lift"], s.object_bottom_z(target) - s.table_z)
            # falling, still high, touching nothing: let go too early (a grasp that loosens for a
            # moment while lifting moves up, not down)
            if (not st["dropped"] and s.object_velocity(target)[5] < -FALLING and com - s.table_z > DROP_HEIGHT
                    and s.object_bottom_z(target) - s.table_z > DROP_HEIGHT and not s.contact_bodies(target)):
                st["dropped"] = True

        sim.monitor = monitor

    def paper_success(self, sim, target, reference) -> bool:
        st = sim.skill_state
        return bool(
            st.get("max_lift", 0.0) >= MIN_LIFT
            and not st.get("dropped", False)
            and sim.touching(target, "table")
            and not sim.touching(target, "gripper")
            and self.upright(sim, target)
            and sim.object_speed(target) < REST_SPEED
        )

    def target_faults(self, sim, target, reference):
        return unmet(on_the_table_top=sim.on_table(target))

    def upright(self, sim, target) -> bool:
        tilt = sim.object_tilt(target)
        flipped_ok = sim.catalog[target].shape.template in FLIP_SYMMETRIC
        return tilt < MAX_TILT_DEG or (flipped_ok and tilt > 180.0 - MAX_TILT_DEG)

    def expert_plan(self, sim, target, reference):
        grasp, yaw = object_grasp(sim, target)
        safe = lift_height(sim, target)
        yield Waypoint(above(grasp, safe), yaw, 1.0, tol=0.02)
        yield Waypoint(grasp, yaw, 1.0, tol=0.006, hold=1)
        yield grip_waypoint(grasp, yaw, 0.0)
        # gently up, and straight back down: a pause at the top would be a timer too
        yield Waypoint(grasp + np.array([0.0, 0.0, HOLD_LIFT]), yaw, 0.0, tol=0.012, speed=0.4)
        # set it down where its base meets the table again (the grasp may have slipped a little)
        tcp, _ = sim.controller.tcp_pose()
        down = tcp[2] - (sim.object_bottom_z(target) - sim.table_z) + 0.004
        yield Waypoint(above(tcp, down), yaw, 0.0, tol=0.006, hold=1, speed=0.5)
        yield grip_waypoint(above(tcp, down), yaw, 1.0)
        yield Waypoint(above(tcp, down + 0.1), yaw, 1.0, tol=0.02, hold=2)
