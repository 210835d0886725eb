"""Layout cues: can a policy tell the target from the layout alone, without reading a word?

If the scene generator places a skill's target differently from the other objects (nearer the
hand, nearer the middle, nearer the robot, with a guard next to it), a policy that reads the verb
but not which object is named, and acts on "the nearest object" or "the object with another right
behind it", scores above chance. This audit measures, for
each skill and level of the protocol's own generator, how often each such rule picks the target,
against chance (the mean of 1/n over the episodes' object counts).

    python -m seawave_sim.benchmark.layout_cues --levels='[2,3,4]' --n=400

Positions are the scene spec's (x, y) at generation, base frame; the hand's home is the TCP at
robot.Q_HOME. Door skills have no target object and are left out.
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from functools import lru_cache

import numpy as np

from seawave_sim.guards import HEIGHT_TIE, has_neighbour


def _lane_fronts(xy, r) -> list[int]:
    return [i for i in range(len(xy)) if has_neighbour(xy, r, i, 0, 0.11, behind_only=True)]


def _tallest_front(xy, r, h) -> list[int]:
    """Among the objects with another right behind them, the tallest (all those within
    guards.HEIGHT_TIE of it tie: a centimetre is about a pixel at 96 px)."""
    fronts = _lane_fronts(xy, r)
    top = max((h[i] for i in fronts), default=None)
    return [i for i in fronts if h[i] >= top - HEIGHT_TIE]


# Rules that read only the layout: each gives the objects it would choose among (uniformly).
# The first four are the simple ones; the next two read the guards' structure (seawave_sim/guards.py):
# an object with another right behind it in its lane, or right beside it in its band; the last
# adds the objects' heights (catalog) to the first of those.
RULES = {
    "nearest_hand": lambda xy, r, h, hand: [int(np.argmin(np.linalg.norm(xy - hand, axis=1)))],
    "most_central": lambda xy, r, h, hand: [int(np.argmin(np.abs(xy[:, 1])))],
    "nearest_robot": lambda xy, r, h, hand: [int(np.argmin(xy[:, 0]))],
    "farthest_robot": lambda xy, r, h, hand: [int(np.argmax(xy[:, 0]))],
    "lane_behind": lambda xy, r, h, hand: _lane_fronts(xy, r),
    "band_beside": lambda xy, r, h, hand: [i for i in range(len(xy)) if has_neighbour(xy, r, i, 1, 0.10)],
    # a decoy much shorter or taller than the target would single it out to a policy that sees heights
    "tallest_front": lambda xy, r, h, hand: _tallest_front(xy, r, h),
}


@lru_cache(maxsize=1)
def home_tcp_xy() -> np.ndarray:
    """The TCP's (x, y) at the home pose every episode starts from (pinocchio forward kinematics)."""
    import pinocchio as pin

    from seawave_sim import robot

    model, data, tcp = robot.pinocchio_model()
    pin.framesForwardKinematics(model, data, np.asarray(robot.Q_HOME, dtype=float))
    return np.asarray(data.oMf[tcp].translation[:2], dtype=float)


def episode_cues(spec, hand: np.ndarray) -> dict[str, float] | None:
    """Per rule, the chance it picks the target of one episode (uniform among its choices; a rule
    that chooses nothing falls back to a uniform guess). None: no target object, or it is alone."""
    from seawave_sim.catalog import load_catalog
    from seawave_sim.footprints import footprint

    if spec.target is None or len(spec.scene.objects) < 2:
        return None
    names = [o.name for o in spec.scene.objects]
    xy = np.array([[o.x, o.y] for o in spec.scene.objects])
    radii = [footprint(n).bounding_radius for n in names]
    heights = [load_catalog().get(n).height for n in names]
    t = names.index(spec.target)
    out = {}
    for rule, f in RULES.items():
        chosen = f(xy, radii, heights, hand) or list(range(len(names)))
        out[rule] = (t in chosen) / len(chosen)
    return out


def audit(levels=(2, 3, 4), n: int = 400, protocol_seed: int | None = None) -> dict:
    """{level: {skill: {"n", "chance", rule: rate}}} over the first n protocol episodes of each level."""
    from seawave_sim.benchmark.protocol import PROTOCOL_SEED, protocol_episodes

    hand = home_tcp_xy()
    seed = PROTOCOL_SEED if protocol_seed is None else protocol_seed
    out: dict = {}
    for level in levels:
        hits: dict = defaultdict(lambda: defaultdict(int))
        for spec in protocol_episodes(f"level_{level}", n, protocol_seed=seed):
            cues = episode_cues(spec, hand)
            if cues is None:
                continue
            h = hits[spec.skill]
            h["n"] += 1
            h["chance"] += 1.0 / len(spec.scene.objects)
            for rule, hit in cues.items():
                h[rule] += hit
        out[level] = {skill: {"n": h["n"], "chance": h["chance"] / h["n"],
                              **{rule: h[rule] / h["n"] for rule in RULES}} for skill, h in sorted(hits.items())}
    return out


def worst_excess(table: dict) -> tuple[float, str]:
    """The largest rate above chance over all skills, levels and rules, and where it is."""
    best = (-1.0, "")
    for level, skills in table.items():
        for skill, row in skills.items():
            for rule in RULES:
                excess = row[rule] - row["chance"]
                if excess > best[0]:
                    best = (excess, f"level {level} {skill} {rule}: {row[rule]:.0%} vs chance {row['chance']:.0%} "
                                    f"(n={row['n']})")
    return best


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--levels", default="[2,3,4]", help="JSON list of levels 2-4 (level 1 has one object)")
    p.add_argument("--n", type=int, default=400, help="protocol episodes per level")
    p.add_argument("--json", default=None, help="also write the table to this file")
    args = p.parse_args(argv)
    levels = json.loads(args.levels)
    bad = [lv for lv in levels if lv not in (2, 3, 4)]
    if bad:
        p.error(f"--levels: {bad} not in the valid choices [2, 3, 4]")
    table = audit(levels, args.n)
    print(f"{'level':>5} {'skill':<11} {'n':>4} {'chance':>7} " + " ".join(f"{r:>14}" for r in RULES))
    for level, skills in table.items():
        for skill, row in skills.items():
            print(f"{level:>5} {skill:<11} {row['n']:>4} {row['chance']:>7.0%} "
                  + " ".join(f"{row[r]:>14.0%}" for r in RULES))
    excess, where = worst_excess(table)
    print(f"largest excess over chance: {excess:+.0%} ({where})")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({str(k): v for k, v in table.items()}, f, indent=1)


if __name__ == "__main__":
    main()
