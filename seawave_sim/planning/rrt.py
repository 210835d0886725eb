"""Joint-space planning with OMPL's RRTConnect, then OMPL's shortcutting and B-spline smoothing.

Deterministic: OMPL draws every sampler's and simplifier's seed from one process-wide generator, so
each plan reseeds it (`seed`) and bounds the simplification by steps, not seconds. Otherwise the
same episode seed gives another path whenever a worker has planned other episodes before, or the
machine is busier (docs/EXPERIMENTS.md, series Y)."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from seawave_sim import robot

ou.setLogLevel(ou.LogLevel.LOG_ERROR)  # OMPL logs every solve at INFO; keep worker output readable


def plan_joint_path(
    valid,
    q_start: np.ndarray,
    q_goal: np.ndarray,
    time_budget: float = 1.0,
    resolution: float = 0.004,
    simplify_steps: int = 150,
    seed: int = 0,
) -> np.ndarray | None:
    """A collision-free joint path (N x 7, start and goal included) or None if RRTConnect finds
    none within `time_budget` seconds. `valid(q)` is the state validity checker; motions are
    checked at `resolution` (fraction of the joint space's extent, ~0.05 rad here). The same
    arguments give the same path; `simplify_steps` bounds the simplifier's termination checks
    (expert plans converge within 24-72).
    """
    _reseed(seed)
    space = ob.RealVectorStateSpace(7)
    bounds = ob.RealVectorBounds(7)
    for i in range(7):
        bounds.setLow(i, float(robot.Q_MIN[i]))
        bounds.setHigh(i, float(robot.Q_MAX[i]))
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)
    ss.setStateValidityChecker(lambda s: bool(valid(np.array([s[i] for i in range(7)]))))
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(resolution)
    start, goal = si.allocState(), si.allocState()
    for i in range(7):
        start[i], goal[i] = float(q_start[i]), float(q_goal[i])
    ss.setStartAndGoalStates(start, goal)
    ss.setPlanner(og.RRTConnect(si))
    solved = ss.solve(float(time_budget))
    if not solved or not ss.haveExactSolutionPath():
        return None
    checks = iter(range(simplify_steps))
    ss.simplifySolution(ob.PlannerTerminationCondition(lambda: next(checks, None) is None))
    path = ss.getSolutionPath()
    out = np.array([[path.getState(k)[i] for i in range(7)] for k in range(path.getStateCount())])
    out[0], out[-1] = q_start, q_goal
    return out


def _reseed(seed: int) -> None:
    """Reseed OMPL's seed generator: the planner, samplers and simplifier built after this draw from it.
    OMPL warns at LOG_ERROR that instances made earlier keep their state, which is what we want."""
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    try:
        ou.RNG.setSeed(int(seed) % (2**31 - 1) + 1)  # OMPL refuses 0
    finally:
        ou.setLogLevel(ou.LogLevel.LOG_ERROR)


def densify(path: np.ndarray, max_step: float = 0.02) -> np.ndarray:
    """Linear interpolation of a joint path so no joint moves more than max_step rad per sample."""
    pts = [path[0]]
    for a, b in pairwise(path):
        n = max(1, int(np.ceil(np.abs(b - a).max() / max_step)))
        pts += [a + (b - a) * (k / n) for k in range(1, n + 1)]
    return np.array(pts)
