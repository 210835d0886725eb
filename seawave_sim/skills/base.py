"""What every skill is: its scene needs, its initial state, its success predicates, its expert.

Skills are small classes in the style of ManiSkill tasks. Success predicates read physics state
only (body poses, contacts, joint angles), never the expert's bookkeeping.

Every skill has two predicates:
* `paper_success`: the paper's condition on the target alone (its thresholds, as in the README's
  skill table), kept so that our numbers stay comparable with the paper's;
* `success` (clean, the headline): the paper's condition, extra conditions on the target that make
  the skills exclusive (a push keeps the object upright on the table and does not carry it, ...),
  and nothing else disturbed: every other object (B of move_near included) within 3 cm of where it
  started in the table plane, still upright if it started upright, on the table and at rest.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seawave_sim.control import MAX_DPOS, MAX_DROT, R_DOWN, matrix_to_euler, rot_z
from seawave_sim.robot import MAX_OPENING
from seawave_sim.shapes import ROUND_TEMPLATES
from seawave_sim.sim import UPRIGHT_DEG, Simulation

DISTURB_DIST = 0.03  # m in the table plane: an object moved further than this was disturbed
REST_SPEED = 0.05  # m/s: "still" / "at rest"
# control steps an expert waits after a gripper command before it moves on: the fingers close or
# open within one 10 Hz step (0.08 -> 0.025-0.065 m on the first step, then a few mm), and every frame
# held after that is the same input asking for "wait" or "go", told apart only by a timer that a
# one-frame policy cannot see (docs/EXPERIMENTS.md, series L of 2026-12-23)
GRIP_SETTLE = 1
GRIP_TIMEOUT = GRIP_SETTLE + 3  # steps: a grip that is not reached by then moves on regardless
# Changes whenever the experts demonstrate the same scene differently: a dataset must not be resumed
# across such a change (recorded in a generation's identity).
EXPERT_VERSION = "grip-settle-1"
LEGACY_EXPERT = "grip-waits-6"  # what datasets made before the version was recorded hold
NO_TILT_TEMPLATES = ROUND_TEMPLATES  # balls, lying fruit and capsules roll: rolling in place is not toppling


@dataclass(frozen=True)
class Outcome:
    paper: bool  # the paper's target-only condition
    clean: bool  # the headline: paper + exclusive target conditions + nothing else disturbed
    disturbed: tuple[str, ...] = ()  # "<object>: <why>" for each disturbed non-target object
    target_faults: tuple[str, ...] = ()  # the target's clean conditions that do not hold


def unmet(**conditions: bool) -> tuple[str, ...]:
    """The names (underscores as spaces) of the conditions that do not hold."""
    return tuple(k.replace("_", " ") for k, ok in conditions.items() if not ok)


def disturbance(sim: Simulation, i: int) -> str | None:
    """Why object i no longer counts as undisturbed (None if it is)."""
    moved = float(np.linalg.norm(sim.object_pos(i)[:2] - sim.initial_object_pos[i][:2]))
    if moved > DISTURB_DIST:
        return f"moved {100 * moved:.1f} cm"
    if (sim.initial_upright[i] and sim.catalog[i].shape.template not in NO_TILT_TEMPLATES
            and sim.object_tilt(i) > UPRIGHT_DEG):
        return f"tilted {sim.object_tilt(i):.0f} deg"
    if not sim.on_table(i):
        return "off the table top (lifted, stacked or fallen)"
    if sim.object_speed(i) > 2 * REST_SPEED:
        return "moving"
    return None


def disturbed_objects(sim: Simulation, exclude) -> tuple[str, ...]:
    out = []
    for i in range(len(sim.body_ids)):
        if i in exclude:
            continue
        why = disturbance(sim, i)
        if why:
            out.append(f"{sim.spec.objects[i].name}: {why}")
    return tuple(out)


def stands_as_placed(sim: Simulation, i: int) -> bool:
    """Upright if it started upright (balls excepted: they roll)."""
    if not sim.initial_upright[i] or sim.catalog[i].shape.template in NO_TILT_TEMPLATES:
        return True
    return sim.object_tilt(i) <= UPRIGHT_DEG


@dataclass
class Waypoint:
    pos: np.ndarray  # TCP target (m, base frame)
    yaw: float  # gripper yaw about base z (rad); the gripper stays pointing down unless R is given
    grip: float  # gripper command, 1 open .. 0 closed
    tol: float = 0.008  # m; reached when the TCP is this close
    hold: int = 0  # control steps to wait once reached (e.g. for the fingers to close)
    timeout: int = 40  # control steps before moving on regardless
    speed: float = 0.9  # fraction of the action limit

    @property
    def rotation(self) -> np.ndarray:
        """The goal TCP orientation: top-down, turned by yaw."""
        return rot_z(self.yaw) @ R_DOWN


def wrap_grasp_yaw(yaw: float) -> float:
    """The gripper is symmetric under a half turn: pick the equivalent yaw in [-pi/2, pi/2)."""
    return (yaw + np.pi / 2) % np.pi - np.pi / 2


class WaypointExpert:
    """Drives the TCP through waypoints with the same 7-d delta actions a policy emits.

    `plan` is a generator: it yields waypoints and is resumed after each one is reached, so later
    waypoints can be computed from the physics state at that time (e.g. after a grasp).
    """

    def __init__(self, sim: Simulation, plan):
        self.sim = sim
        self.plan = plan
        self.wp: Waypoint | None = next(self.plan, None)
        self.count = 0
        self.held = 0

    @property
    def done(self) -> bool:
        return self.wp is None

    def act(self) -> np.ndarray:
        c = self.sim.controller
        pos, R = c.tcp_pose()
        if self.wp is None:
            return hold_action(c)
        wp = self.wp
        action = step_toward(pos, R, wp.pos, wp.rotation, wp.speed, wp.grip)
        self.count += 1
        reached = waypoint_reached(wp, pos, R)
        if reached:
            self.held += 1
        if (reached and self.held > wp.hold) or self.count >= wp.timeout:
            self.wp = next(self.plan, None)
            self.count = self.held = 0
        return action


def hold_action(controller) -> np.ndarray:
    """Stay put with the gripper as it is (what an expert emits once its plan is done)."""
    return np.array([0, 0, 0, 0, 0, 0, controller.opening() / MAX_OPENING], dtype=np.float32)


def step_toward(pos, R, p_goal, R_goal, speed: float, grip: float, R_from=None) -> np.ndarray:
    """One 7-d action moving the TCP toward (p_goal, R_goal) at `speed` x the action limits.
    The rotation is the step from `R_from` when given (the controller's commanded orientation:
    then a held orientation commands exactly zero, instead of correcting the arm's tracking
    error every step), else from the measured R."""
    err = p_goal - pos
    step = MAX_DPOS * speed
    n = np.linalg.norm(err)
    dpos = err if n <= step else err * (step / n)
    R_from = R if R_from is None else R_from
    drot = np.clip(matrix_to_euler(R_goal @ R_from.T), -MAX_DROT * speed, MAX_DROT * speed)
    return np.concatenate([dpos, drot, [grip]]).astype(np.float32)


def waypoint_reached(wp: Waypoint, pos, R) -> bool:
    R_goal = wp.rotation
    return bool(np.linalg.norm(wp.pos - pos) < wp.tol and np.abs(matrix_to_euler(R_goal @ R.T)).max() < 0.05)


class Skill:
    name: str = ""
    needs_target = True  # acts on a catalog object
    needs_reference = False  # Move A near B
    needs_door = False
    verb = ""  # level-1 verb phrase

    def supports(self, obj) -> bool:
        return self.name in obj.skills

    def setup(self, sim: Simulation, target: int | None, reference: int | None) -> None:
        """Adjust the initial state after the scene settles (default: nothing)."""

    def paper_success(self, sim: Simulation, target: int | None, reference: int | None) -> bool:
        """The paper's condition on the target alone."""
        raise NotImplementedError

    def target_faults(self, sim: Simulation, target: int | None, reference: int | None) -> tuple[str, ...]:
        """The extra conditions on the target for clean success that do not hold (default: none)."""
        return ()

    def evaluate(self, sim: Simulation, target: int | None, reference: int | None) -> Outcome:
        paper = bool(self.paper_success(sim, target, reference))
        if not paper:
            return Outcome(False, False)
        disturbed = disturbed_objects(sim, exclude={target})
        faults = tuple(self.target_faults(sim, target, reference))
        return Outcome(True, not disturbed and not faults, disturbed, faults)

    def success(self, sim: Simulation, target: int | None, reference: int | None) -> bool:
        """Clean success (the headline number)."""
        return self.evaluate(sim, target, reference).clean

    def expert_plan(self, sim: Simulation, target: int | None, reference: int | None):
        raise NotImplementedError

    def expert(self, sim: Simulation, target: int | None, reference: int | None) -> WaypointExpert:
        return WaypointExpert(sim, self.expert_plan(sim, target, reference))

    def level1(self, target_name: str | None, reference_name: str | None = None) -> str:
        if self.needs_reference:
            return f"{self.verb} {target_name} near {reference_name}"
        return f"{self.verb} {target_name}" if self.needs_target else self.verb


# -- shared geometry for the experts -------------------------------------------------------------


PALM_HALF = (0.035, 0.10)  # m: the palm's half extents across and along the closing axis, with margin
PALM_ABOVE_TCP = 0.046  # m from the TCP up to the palm's underside
ROUND_GRASP = ("cylinder", "bottle", "can", "sphere", "bowl")  # graspable across any diameter


def object_grasp(sim: Simulation, i: int) -> tuple[np.ndarray, float]:
    """TCP position and yaw for a top-down grasp of object i across its narrow side, turned (where
    the shape allows: round bodies, near-square boxes) so the 18 cm palm keeps clear of tall
    neighbours."""
    pos = sim.object_pos(i)
    R = sim.data.xmat[sim.body_ids[i]].reshape(3, 3)
    yaw_obj = float(np.arctan2(R[1, 0], R[0, 0]))
    lx, ly, h = sim.dims[i]
    # pads span 0..2 cm above the TCP and the palm starts 4.6 cm above it: grasp a little above
    # mid-height, but high enough on tall objects that their top stays clear of the palm
    z = sim.table_z + float(np.clip(max(h * 0.55 - 0.012, h - 0.035), 0.005, max(h - 0.015, 0.005)))
    # fingers close along the gripper's y axis; align it with the object's narrower side
    yaws = [yaw_obj if ly <= lx else yaw_obj + np.pi / 2]
    template = sim.catalog[i].shape.template
    if template in ROUND_GRASP:
        yaws += [yaws[0] + k * np.pi / 8 for k in range(1, 8)]
    elif template in ("box", "carton") and max(lx, ly) <= 0.065:
        yaws.append(yaws[0] + np.pi / 2)
    best = max(yaws, key=lambda y: _palm_clearance(sim, i, pos, y, z))  # the first on ties
    return np.array([pos[0], pos[1], z]), wrap_grasp_yaw(best)


def _palm_clearance(sim: Simulation, i: int, pos, yaw: float, z: float) -> float:
    """Gap between the palm's footprint at this grasp and every other object tall enough to reach
    it (capped at 5 cm: beyond that all grasps are equally good)."""
    from seawave_sim import footprints

    palm = footprints.Footprint((footprints.rectangle(*PALM_HALF),)).placed(float(pos[0]), float(pos[1]), yaw)
    best = 0.05
    for j, o in enumerate(sim.spec.objects):
        if j == i or sim.table_z + sim.dims[j][2] < z + PALM_ABOVE_TCP:
            continue
        p = sim.object_pos(j)
        R = sim.data.xmat[sim.body_ids[j]].reshape(3, 3)
        other = footprints.placed(o.name, float(p[0]), float(p[1]), float(np.arctan2(R[1, 0], R[0, 0])))
        best = min(best, footprints.gap(palm, other))
    return best


def lift_height(sim: Simulation, i: int) -> float:
    """Transit height of the TCP around object i: above it and above everything standing on the
    table, so straight moves between such points cannot brush a neighbour."""
    return sim.table_z + max(sim.dims[i][2] + 0.08, tallest(sim) + 0.05)


def tallest(sim: Simulation, exclude=()) -> float:
    """Standing height of the tallest object (or the cabinet) on the table, m."""
    hs = [sim.dims[j][2] for j in range(len(sim.dims)) if j not in exclude]
    if sim.has_door:
        from seawave_sim.builder import CABINET

        hs.append(CABINET["height"])
    return max(hs, default=0.0)


def grip_waypoint(pos: np.ndarray, yaw: float, grip: float, tol: float = 0.02) -> Waypoint:
    """Stay at `pos` and command the gripper to `grip`; move on GRIP_SETTLE steps after it is reached
    (GRIP_TIMEOUT steps at most)."""
    return Waypoint(pos, yaw, grip, tol=tol, hold=GRIP_SETTLE, timeout=GRIP_TIMEOUT)


def above(p: np.ndarray, z: float) -> np.ndarray:
    return np.array([p[0], p[1], z])
