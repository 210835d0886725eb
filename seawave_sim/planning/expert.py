"""The motion-planned expert: the skill's own waypoints, with planned free-space transit.

Every waypoint pose is first solved by pinocchio IK (an unreachable key pose fails the episode
early instead of driving the arm into its limits). Transit waypoints (long moves with a loose
tolerance: approach, lift, carry, retreat) get a collision-free joint path from RRTConnect
against the current MuJoCo scene; the path is smoothed, mapped to TCP poses by forward
kinematics and time-parameterised under the action limits with a trapezoidal speed profile.
Near-contact waypoints (grasp descent, push sweep, door arc) keep the skill's short straight
moves. Everything is emitted as the same 7-d delta actions a policy produces, so the recorded
actions alone reproduce the episode.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from itertools import pairwise

import mujoco
import numpy as np

from seawave_sim import robot
from seawave_sim.control import MAX_DPOS, MAX_DROT, ORIENTATION_REFERENCES, matrix_to_euler
from seawave_sim.planning.collision import SceneCollisionChecker
from seawave_sim.planning.ik import IKSolver
from seawave_sim.planning.rrt import densify, plan_joint_path
from seawave_sim.skills.base import Waypoint, hold_action, step_toward, waypoint_reached


class PlanningFailed(RuntimeError):
    """No IK solution or no collision-free path within the budget: the scene is skipped."""

    def __init__(self, reason: str, detail: str = ""):
        super().__init__(f"{reason}: {detail}" if detail else reason)
        self.reason = reason


@dataclass
class PlannerConfig:
    time_budget: float = 1.0  # s of RRTConnect per transit segment
    transit_min_dist: float = 0.05  # m: shorter moves are never planned
    transit_min_tol: float = 0.015  # waypoints with a looser tolerance than this are free-space
    clearance: float = 0.01  # m kept between the arm and the scene
    speed: float = 0.9  # fraction of the action limits along a planned path
    ramp: float = 0.2  # fraction of the path spent accelerating (and decelerating)
    # Command the tool orientation on the slerp between the segment's end orientations, keeping
    # the gripper top-down as the skills intend, instead of whatever orientation the joint path
    # sweeps the wrist through; the collision clearance covers the small change of posture.
    level_gripper: bool = True
    check_ik: bool = True  # solve IK for every waypoint (required for transit goals only)
    # What the rotation command is measured from: "measured" (the TCP's orientation now: the
    # commands then carry the arm's tracking corrections, 2-5 mrad of roll and pitch that no image
    # shows) or "commanded" (the controller's target orientation, which the actions integrate:
    # a held orientation then commands exactly zero).
    orientation_reference: str = "measured"

    def __post_init__(self):
        if self.orientation_reference not in ORIENTATION_REFERENCES:
            raise ValueError(f"orientation_reference must be one of {list(ORIENTATION_REFERENCES)}, "
                             f"got {self.orientation_reference!r}")


class PlannedExpert:
    def __init__(self, sim, plan, target: int | None = None, config: PlannerConfig | None = None, seed: int = 0):
        self.sim, self.plan, self.target = sim, plan, target
        self.cfg = config or PlannerConfig()
        self.rng = np.random.default_rng(seed)
        self.ik = IKSolver()
        self.checker = SceneCollisionChecker(sim, clearance=self.cfg.clearance)
        self.stats = {"plan_s": 0.0, "ik_s": 0.0, "segments_planned": 0, "collision_checks": 0}
        self.path: list[tuple[np.ndarray, np.ndarray]] = []
        c = sim.controller  # the gripper command in force now
        self.prev_grip = float(sim.data.ctrl[c.grip_act] / (0.5 * robot.MAX_OPENING))
        self.wp: Waypoint | None = None
        self._next_waypoint()

    @property
    def done(self) -> bool:
        return self.wp is None

    # -- waypoint handling ---------------------------------------------------------------------
    def _next_waypoint(self) -> None:
        if self.wp is not None:
            self.prev_grip = self.wp.grip
        self.wp = next(self.plan, None)
        self.count = self.held = 0
        self.path = []
        if self.wp is None:
            return
        wp = self.wp
        R_goal = wp.rotation
        q_now = self.sim.data.qpos[self.checker.qadr].copy()
        pos, _ = self.sim.controller.tcp_pose()
        # free space: a long move with a loose tolerance that keeps the gripper command
        # (grasps and releases happen in place, whatever the distance left over)
        transit = (np.linalg.norm(wp.pos - pos) >= self.cfg.transit_min_dist and wp.tol >= self.cfg.transit_min_tol
                   and (wp.grip > 0.5) == (self.prev_grip > 0.5))
        if not (transit or self.cfg.check_ik):
            return
        if transit:
            self.checker.sync(attach=self._held_object())
        t = time.perf_counter()
        q_goal = self.ik.solve(wp.pos, R_goal, q_now, rng=self.rng, accept=self.checker.valid if transit else None)
        self.stats["ik_s"] += time.perf_counter() - t
        if q_goal is None and transit:
            raise PlanningFailed("ik", f"no collision-free IK solution for TCP {np.round(wp.pos, 3).tolist()}")
        if q_goal is None:
            # a contact move past the arm's reach (e.g. the end of a long push sweep): the straight
            # move gets as close as it can and the success predicate judges the outcome
            self.stats["unreachable_waypoints"] = self.stats.get("unreachable_waypoints", 0) + 1
            return
        if transit:
            self._plan_transit(q_now, q_goal)

    def _held_object(self) -> int | None:
        # attached for planning only while the gripper is commanded shut on the target
        if self.target is None or self.wp.grip > 0.5 or self.prev_grip > 0.5:
            return None
        return self.target if self.sim.touching(self.target, "gripper") else None

    def _plan_transit(self, q_now: np.ndarray, q_goal: np.ndarray) -> None:
        t = time.perf_counter()
        joint_path = plan_joint_path(self.checker.valid, q_now, q_goal, time_budget=self.cfg.time_budget,
                                     seed=int(self.rng.integers(2**31 - 1)))  # the episode's seed decides the path
        self.stats["plan_s"] += time.perf_counter() - t
        self.stats["collision_checks"] = self.checker.checks
        if joint_path is None:
            raise PlanningFailed("no_path", f"RRTConnect found no path within {self.cfg.time_budget} s")
        self.stats["segments_planned"] += 1
        poses = [self.ik.fk(q) for q in densify(joint_path)]
        commanded = self.cfg.orientation_reference == "commanded"
        if commanded:
            # FK of the measured start (and of the IK goal) carries the tracking error: slerp from
            # the commanded orientation to the waypoint's own instead
            poses[0], poses[-1] = (poses[0][0], self.sim.controller.target_R), (poses[-1][0], self.wp.rotation)
        if commanded or self.cfg.level_gripper:
            poses = _level_orientation(poses)
        self.path = self._time_parameterise(poses)

    def _time_parameterise(self, poses):
        """Resample the pose sequence at control steps with a trapezoidal speed profile whose peak
        stays within speed x the action limits, in both position and rotation."""
        vmax, wmax = self.cfg.speed * MAX_DPOS, self.cfg.speed * MAX_DROT
        cost = [0.0]
        for (p0, R0), (p1, R1) in pairwise(poses):
            rot = np.linalg.norm(matrix_to_euler(R1 @ R0.T), np.inf)
            cost.append(cost[-1] + max(np.linalg.norm(p1 - p0) / vmax, rot / wmax))
        total = cost[-1]
        r = self.cfg.ramp
        n = max(1, int(np.ceil(total / (1.0 - r))))  # peak speed = average / (1 - r)
        out = []
        for k in range(1, n + 1):
            s = _trapezoid(k / n, r) * total
            i = min(int(np.searchsorted(cost, s)), len(poses) - 1)
            out.append(poses[i])
        return out

    # -- acting -------------------------------------------------------------------------------
    def act(self) -> np.ndarray:
        c = self.sim.controller
        pos, R = c.tcp_pose()
        if self.wp is None:
            return hold_action(c)
        wp = self.wp
        R_from = c.target_R if self.cfg.orientation_reference == "commanded" else None
        if self.path:  # follow the planned path at full rate, then settle on the waypoint below
            p_goal, R_goal = self.path.pop(0)
            action = step_toward(pos, R, p_goal, R_goal, 1.0, wp.grip, R_from)
            if self.path:
                return action
        else:
            action = step_toward(pos, R, wp.pos, wp.rotation, wp.speed, wp.grip, R_from)
        self.count += 1
        reached = waypoint_reached(wp, pos, R)
        if reached:
            self.held += 1
        if (reached and self.held > wp.hold) or self.count >= wp.timeout:
            self._next_waypoint()
        return action


def _trapezoid(u: float, r: float) -> float:
    """Normalised distance travelled at normalised time u with accel/decel phases of length r."""
    v = 1.0 / (1.0 - r)
    if u < r:
        return 0.5 * v * u * u / r
    if u > 1 - r:
        return 1.0 - 0.5 * v * (1 - u) ** 2 / r
    return 0.5 * v * r + v * (u - r)


def _level_orientation(poses):
    """FK positions of the path with orientations slerped from its first to its last pose."""
    R0, R1 = poses[0][1], poses[-1][1]
    q0, q1 = np.empty(4), np.empty(4)
    mujoco.mju_mat2Quat(q0, R0.flatten())
    mujoco.mju_mat2Quat(q1, R1.flatten())
    if q0 @ q1 < 0:
        q1 = -q1
    dist = np.cumsum([0.0] + [np.linalg.norm(b[0] - a[0]) for a, b in pairwise(poses)])
    u = dist / dist[-1] if dist[-1] > 1e-9 else np.linspace(0, 1, len(poses))
    out = []
    for (p, _), t in zip(poses, u):
        q = _slerp(q0, q1, float(t))
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, q)
        out.append((p, R.reshape(3, 3)))
    return out


def _slerp(a, b, t):
    d = float(np.clip(a @ b, -1.0, 1.0))
    if d > 0.9995:
        q = a + t * (b - a)
    else:
        th = np.arccos(d)
        q = (np.sin((1 - t) * th) * a + np.sin(t * th) * b) / np.sin(th)
    return q / np.linalg.norm(q)
