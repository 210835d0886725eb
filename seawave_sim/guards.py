"""Where the scene generator puts "guard" distractors, so that a motion that ignores the scene
cannot do the asked skill without disturbing something else.

Pushes and knock over succeed on the target alone, so a sweep across the workspace would win them
whenever it happened to meet the target first. For these skills the first distractors are placed
where such a sweep meets them first, yet clear of what the skill itself needs (the pusher's
approach, the fall path):

* push_front: in the target's lane, behind it (nearer the robot): a forward sweep meets it first.
  Push guards are at least as tall as the target (up to 12 cm), so no sweep can pass over them.
* push_aside: in the target's band, on the side the pusher comes from, close enough that shoving
  the target the other way drives it into the guard (which is then moving: disturbed) before it
  has gone 10 cm. Target and guard form a pair, both within |y| <= 0.18 and each with its far side
  clear, and the target is pushed away from the guard (to either side): either member could be the
  one asked for, so the pair does not say which (seawave_sim/benchmark/layout_cues.py). Before
  this the target was always pushed towards the middle with its guard outside it, which made it
  the object nearest the hand in 78 % of level-2 episodes against 43 % chance.
* knock_over (clean success needs the target toppled away from the robot): behind it in its lane,
  at least as tall as the target, so no forward sweep at any height reaches the target first; a
  second distractor stands beside it, where the target toppled sideways would land.
* A lane guard says "the object in front of me is the target" to a policy that reads the verb but
  not the object's name. So at levels 2-4 push_front and knock_over scenes hold four objects: the
  target and its lane guard, and a decoy placed as a target would be (room ahead, a lane guard of
  its own behind it). knock_over's decoy is the target's side guard, and the target is the decoy's.
  Its height is within DECOY_HEIGHT_RATIO of the target's, as likely taller as shorter, so neither
  "the shorter front" (a sweep passes over it) nor "the taller front" marks the target.
* A scene that lacks any of these (missing_guards: place_objects fell back to a free spot, or a
  level-4 description's own layout had no room) is not used: scene_gen.sample_episode draws another
  instruction.

(The door skills need no guards: their clean success needs the door moved by its handle.)
All offsets are between bounding circles (what the experts use) and are sampled, so a guard's
place does not repeat from scene to scene. A guard that does not fit falls back to a free spot.
"""

from __future__ import annotations

import numpy as np

GUARD_X = (0.28, 0.70)  # guards need not be grasped: they may stand nearer the robot than targets
LANE_GAP = {"push_front": (0.075, 0.10), "knock_over": (0.08, 0.10)}  # behind: room for the hand
# beside a push_aside target, on the pusher's side: room for the hand, and a shove the other way
# drives the target into it (and sets it moving) before the target has gone 10 cm
ASIDE_GAP = (0.07, 0.085)
KNOCK_SIDE_GAP_MAX = 0.125  # m: knock_over's side guard at most this far from the target (sample_guard)
GAP_SLACK = 0.01  # m: missing_guards accepts a guard this much beyond the farthest one sampled
GUARDED = ("push_front", "push_aside", "knock_over")
# A lane guard marks the object in front of it as the target, so these skills also get a decoy:
# an object placed as their target would be (room ahead, another right behind it in its lane).
DECOYED = ("push_front", "knock_over")


def guard_kinds(skill: str, n_distractors: int, rng: np.random.Generator) -> list[str]:
    """Which guard each of the first distractors becomes (the rest are placed freely)."""
    if skill not in GUARDED or n_distractors == 0:
        return []
    if skill in DECOYED and n_distractors >= 3:  # knock_over's decoy is its side guard as well
        return ["lane", "side" if skill == "knock_over" else "decoy", "decoy_lane"]
    if skill == "knock_over":
        return ["lane", "side"][:n_distractors]
    return ["lane" if skill == "push_front" else "side"]


def target_x_low(skill: str, kinds: list[str], r_target: float, r_guard: float) -> float:
    """Smallest x of a target whose lane guard (behind it) must still fit on the table."""
    if kinds[:1] != ["lane"]:
        return 0.0
    return GUARD_X[0] + r_guard + LANE_GAP[skill][1] + r_target


def sample_guard(kind: str, skill: str, rng: np.random.Generator, r: float, target, r_target: float,
                 push_dir: float = 0.0):
    """A candidate (x, y) for a guard of bounding radius r."""
    tx, ty = target
    if kind == "lane":  # behind the target in its lane
        gap = rng.uniform(*LANE_GAP[skill])
        return np.array([tx - (r_target + gap + r), ty + rng.uniform(-0.015, 0.015)])
    if skill == "push_aside":  # on the side the pusher comes from
        gap = rng.uniform(*ASIDE_GAP)
        return np.array([tx + rng.uniform(-0.015, 0.015), ty - push_dir * (r_target + gap + r)])
    # knock_over, beside: far enough for the striking hand (+-9 cm about the strike line), near
    # enough that the toppled target lands on it
    gap = rng.uniform(max(0.06, 0.115 - r_target), max(0.07, KNOCK_SIDE_GAP_MAX - r_target))
    side = 1.0 if rng.random() < 0.5 else -1.0
    return np.array([tx + rng.uniform(-0.02, 0.02), ty + side * (r_target + gap + r)])


# knock_over's decoy is within this ratio of the target's height either way: a much shorter one
# lets a sweep pass over it to the target (level 3 drew a 9 cm glue stick beside 21 cm bottles), a
# band rather than "at least as tall" keeps "the taller of the two" from marking either
DECOY_HEIGHT_RATIO = 1.5
HEIGHT_TIE = 0.015  # m: heights this close count as equal (about a pixel at 96 px), for decoys and the audit
MIN_DECOY_CHOICES = 3  # fewer decoys than this in the object set: draw from the whole catalog too


def decoy_height_range(skill: str, target_height: float) -> tuple[float, float]:
    if skill != "knock_over":
        return 0.0, np.inf
    return target_height / DECOY_HEIGHT_RATIO, target_height * DECOY_HEIGHT_RATIO


PUSH_GUARD_MAX_H = 0.12  # m: a taller guard right behind a push target stands in the arm's way


def guard_height_range(skill: str, target_height: float) -> tuple[float, float]:
    """Heights a guard needs: at least the target's, so a sweep high enough to move the target
    cannot pass over the guard (pushes: capped, so the arm reaching low behind it clears it)."""
    if skill == "knock_over":
        return target_height, np.inf
    return min(target_height, PUSH_GUARD_MAX_H), PUSH_GUARD_MAX_H


def stands_still(o) -> bool:
    """Objects that stay where they are put (standing prolate ellipsoids topple by themselves)."""
    if o.shape.template != "ellipsoid":
        return True
    a, b, c = o.shape.params["radii"]
    return c <= min(a, b)


def pick_guard(entry: dict, skill: str, target_height: float, pool: list[str], rng: np.random.Generator,
               catalog, exclude=()) -> str | None:
    """A guard of the height guard_height_range asks for: from the scene's object set if it has
    one, else from the whole catalog (any object the level's rules allow beside the target that
    stands still), none of `exclude` (the scene's objects so far); None if there is none."""
    lo, hi = guard_height_range(skill, target_height)

    def fits(o) -> bool:
        return (lo <= o.height <= hi and stands_still(o) and o.id not in (entry.get("target"), entry.get("reference"))
                and o.id not in exclude
                and o.category not in set(entry.get("avoid_categories") or ()))

    for ids in (pool, list(catalog.ids())):
        cands = sorted(i for i in ids if fits(catalog.get(i)))
        if cands:
            return str(rng.choice(cands))
    return None


def has_neighbour(xy, radii, i: int, along: int, reach: float, behind_only: bool = False) -> bool:
    """Another object lies in object i's lane (along=0, x) or band (along=1, y), its footprint
    within `reach` of i's; with behind_only, on the robot's side of it (smaller x or y)."""
    for j in range(len(xy)):
        d = np.asarray(xy[j], dtype=float) - np.asarray(xy[i], dtype=float)
        if (j != i and abs(d[1 - along]) < 0.03 and 0 < abs(d[along]) - radii[i] - radii[j] < reach
                and (not behind_only or d[along] < 0)):
            return True
    return False


def missing_guards(skill: str, xy, radii, t: int) -> list[str]:
    """The guards a level 2-4 target of this skill needs that the layout lacks ([] for skills
    without guards), and for the skills in DECOYED a decoy with its own lane guard: the
    place_objects fallbacks (a guard put on a free spot, a level-4 description's own layout) can
    leave a target that a sweep reaches first, or the only object with a guard behind it."""
    if skill not in GUARDED:
        return []
    if skill == "push_aside":
        return [] if has_neighbour(xy, radii, t, 1, ASIDE_GAP[1] + GAP_SLACK) else ["side"]
    lane = LANE_GAP[skill][1] + GAP_SLACK
    need = {"lane": has_neighbour(xy, radii, t, 0, lane, behind_only=True),
            "decoy": any(has_neighbour(xy, radii, j, 0, lane, behind_only=True) for j in range(len(xy)) if j != t)}
    if skill == "knock_over":
        need["side"] = has_neighbour(xy, radii, t, 1, KNOCK_SIDE_GAP_MAX + GAP_SLACK)
    return [k for k, ok in need.items() if not ok]
