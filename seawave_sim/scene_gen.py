"""Automatic scene generation (paper: "Automatic Scene Generation"): pick a table, pick n objects,
place them collision-free at random (x, y, yaw) in the reachable workspace.

n = 1 at level 1, 2..3 at levels 2-4, 4..6 for the "more distractors" test. Door skills put the
hinged cabinet on the table (it counts as the one object at level 1) and keep the other objects
out of the door's swing.
"""

from __future__ import annotations

import dataclasses
import math
import random
from functools import lru_cache
from importlib import resources

import numpy as np

from seawave_sim import footprints, guards
from seawave_sim.builder import CABINET
from seawave_sim.scene import (
    LEVELS,
    VARIANTS,
    Camera,
    DoorPlacement,
    EpisodeSpec,
    Lighting,
    ObjectPlacement,
    SceneSpec,
    SpecError,
    check_choice,
)
from seawave_sim.skills import get_skill
from seawave_sim.skills.push import BAND_MARGIN, aside_direction
from seawave_sim.tables import WORKSPACE_X, WORKSPACE_Y, table_ids

DEFAULT_OBJECT_SET = "paper_train"
# Changes whenever the generator lays out the same seed differently at levels 2-4 (level-1 scenes
# have been laid out alike throughout): a dataset must not be resumed across such a change.
LAYOUT_VERSION = "guarded-2026-12"  # push_aside pairs, push_front / knock_over decoys, no unguarded targets
LEGACY_LAYOUT = "guards-2026-11"  # what datasets made before the version was recorded hold
MIN_GAP = 0.04  # m between object footprints (real shapes at their yaws), so a gripper fits between them
GUARD_Y = 0.32  # |y| a guard distractor may reach (it is only met, never grasped)
ASIDE_Y = 0.18  # |y| of push_aside targets: room to push 10 cm either way and stay in view
DOOR_X, DOOR_Y = (0.58, 0.66), (-0.12, 0.12)  # cabinet centre ranges (m, base frame)
DOOR_START_DEG = (30.0, 60.0)  # both door skills start ajar: the door's state does not tell which
GUARD_REDRAWS = 12  # instructions drawn at most for a scene whose target has its guards


def layout_version(levels, version: str = LAYOUT_VERSION) -> str:
    """What a dataset of these levels records as its layout (`version` for levels 2-4)."""
    return version if any(lv >= 2 for lv in levels) else "level-1"


def footprint(name: str) -> float:
    """Circumscribed radius of the object's footprint (for keep-out zones and corridors)."""
    return footprints.footprint(name).bounding_radius


def n_objects(level: int, variant: str, rng: np.random.Generator) -> int:
    if variant == "distractors":
        return int(rng.integers(4, 7))
    return 1 if level == 1 else int(rng.integers(2, 4))


def sample_lighting(variant: str, rng: np.random.Generator) -> Lighting:
    if variant != "changing_lights":
        return Lighting()
    warm = rng.uniform(-1, 1)
    tint = (1.0 + 0.15 * warm, 1.0, 1.0 - 0.15 * warm)
    return Lighting(intensity=float(rng.uniform(0.35, 1.7)), azimuth=float(rng.uniform(-math.pi, math.pi)), tint=tint)


def _door_keepout(door: DoorPlacement):
    """Axis-aligned boxes (xmin, xmax, ymin, ymax) covering the cabinet and the quadrant its door
    sweeps (the door hinges on the cabinet's left front edge and swings toward the robot)."""
    d, w = CABINET["depth"], CABINET["width"]
    hx, hy = door.x - d / 2, door.y + w / 2
    body = (door.x - d / 2 - 0.02, door.x + d / 2 + 0.02, door.y - w / 2 - 0.02, door.y + w / 2 + 0.02)
    swing = (hx - w - 0.1, hx + 0.02, hy - w - 0.1, hy + 0.08)
    return [body, swing]


def _corridor_clear(p, r, q, rq, skill: str, push_dir: float = 0.0) -> bool:
    """Keep other objects out of the path a push or a fall will sweep (ahead of the target)."""
    if skill in ("push_front", "knock_over"):
        return not (q[0] > p[0] - r and abs(q[1] - p[1]) < r + rq + 0.05)
    if skill == "push_aside":  # the side it is pushed to
        return not (abs(q[0] - p[0]) < r + rq + 0.05 and (q[1] - p[1]) * push_dir > 0)
    return True


def _in_workspace(p, guard: bool) -> bool:
    x_lo, x_hi = guards.GUARD_X if guard else WORKSPACE_X
    y_hi = GUARD_Y if guard else WORKSPACE_Y[1]
    return bool(x_lo <= p[0] <= x_hi and abs(p[1]) <= y_hi)


def place_objects(names, rng, skill: str, door: DoorPlacement | None, target_index: int | None, tries: int = 200,
                  fixed: dict | None = None):
    """Collision-free (x, y, yaw) for `names` (target first, then reference, then distractors);
    for the skills in guards.GUARDED the first distractors are guards (see seawave_sim/guards.py).
    `fixed` maps names to ObjectPlacements kept as they are (a level-4 description's own layout)."""
    fixed = fixed or {}
    placed: list[tuple[str, np.ndarray, float, float, footprints.Placed]] = []
    keepout = _door_keepout(door) if door else []
    first_free = 0 if target_index is None else 1 + (skill == "move_near")
    free = [k for k in range(first_free, len(names)) if names[k] not in fixed]  # distractors to place
    kinds = guards.guard_kinds(skill, len(free), rng) if target_index is not None else []
    kind_of = dict(zip(free, kinds))
    decoy = free[1] if "decoy_lane" in kinds else None
    anchors = {target_index, decoy} - {None}  # objects whose push or fall path is kept clear
    push_dir = 0.0
    # push_aside with a guard: target and guard form a pair either of which could be the one asked
    # for (each stands on the other's pusher side), in the same band of y as the free distractors,
    # so that the layout does not say which is the target (seawave_sim/benchmark/layout_cues.py)
    pair = skill == "push_aside" and kinds == ["side"] and names[target_index] not in fixed
    if pair:
        push_dir = 1.0 if rng.random() < 0.5 else -1.0
        offset = footprint(names[target_index]) + guards.ASIDE_GAP[1] + footprint(names[free[0]])
    for k, name in enumerate(names):
        r = footprint(name)
        if name in fixed:
            o = fixed[name]
            placed.append((name, np.array([o.x, o.y]), r, o.yaw, footprints.placed(name, o.x, o.y, o.yaw)))
            if k == target_index and skill == "push_aside":
                push_dir = -1.0 if o.y > 0 else 1.0
            continue
        x_lo, x_hi = WORKSPACE_X
        kind = kind_of.get(k)
        if (k == target_index or kind == "decoy") and skill in ("push_front", "knock_over"):
            x_hi = WORKSPACE_X[1] - 0.08  # room ahead, and behind for a guard
            if kinds:
                behind = names[free[0]] if k == target_index else names[free[2]]
                x_lo = max(x_lo, guards.target_x_low(skill, kinds, r, footprint(behind)))
        for attempt in range(tries):
            guard = kind is not None and attempt < tries // 2  # then fall back to a free spot
            if guard and kind == "decoy":
                p = np.array([rng.uniform(x_lo, x_hi), rng.uniform(*WORKSPACE_Y)])
            elif guard:
                t = placed[decoy if kind == "decoy_lane" else target_index]
                p = guards.sample_guard("lane" if kind == "decoy_lane" else kind, skill, rng, r, t[1], t[2], push_dir)
            elif pair and k == target_index:  # its guard (at most `offset` away) fits in the band too
                y_lo, y_hi = (-ASIDE_Y + offset, ASIDE_Y) if push_dir > 0 else (-ASIDE_Y, ASIDE_Y - offset)
                p = np.array([rng.uniform(x_lo, x_hi), rng.uniform(y_lo, min(y_hi, ASIDE_Y))])
            else:
                p = np.array([rng.uniform(x_lo, x_hi), rng.uniform(*WORKSPACE_Y)])
            yaw = float(rng.uniform(-math.pi, math.pi))
            if k == target_index and skill == "push_aside" and not pair:
                p[1] = np.clip(p[1], -ASIDE_Y, ASIDE_Y)  # room on the far side to push into
            if not _in_workspace(p, guard and kind != "decoy") or (pair and k in (target_index, free[0]) and abs(p[1]) > ASIDE_Y):
                continue
            if any(x0 - r < p[0] < x1 + r and y0 - r < p[1] < y1 + r for x0, x1, y0, y1 in keepout):
                continue
            fp = footprints.placed(name, float(p[0]), float(p[1]), yaw)
            ok = True
            for j, (n2, q, r2, _, fq) in enumerate(placed):
                if not footprints.clear(fp, fq, MIN_GAP):
                    ok = False
                    break
                if j in anchors and not _corridor_clear(q, r2, p, r, skill, push_dir):
                    ok = False
                    break
                if k == decoy and not _corridor_clear(p, r, q, r2, skill):
                    ok = False  # the decoy's own path is clear too: it could be the target
                    break
                if pair and j == free[0] and not _corridor_clear(q, r2, p, r, skill, -push_dir):
                    ok = False  # the guard's own far side stays clear: it could be pushed aside as well
                    break
            if skill == "move_near" and k == 1 and np.linalg.norm(p - placed[0][1]) - r - placed[0][2] < 0.14:
                ok = False  # B must start clearly apart from A, or "move A near B" is already true
            if ok:
                placed.append((name, p, r, yaw, fp))
                if k == target_index and skill == "push_aside" and not pair:
                    push_dir = -1.0 if p[1] > 0 else 1.0  # as aside_direction with nothing beside it
                break
        else:
            raise SpecError(f"could not place {name!r} collision-free after {tries} tries")
    if pair:
        xy = np.array([q for _, q, _, _, _ in placed])
        radii = [r for _, _, r, _, _ in placed]
        if aside_direction(xy, radii, target_index) != push_dir:
            # the expert would push the other way than the side kept clear (the guard fell back)
            raise SpecError("push_aside: the layout does not ask for the side kept clear")
        t, rt = xy[target_index], radii[target_index]
        for j, (q, rq) in enumerate(zip(xy, radii)):
            if (j != target_index and abs(q[0] - t[0]) < rt + rq + BAND_MARGIN and (q[1] - t[1]) * push_dir < 0
                    and abs(q[1] - t[1]) - rt - rq < guards.ASIDE_GAP[0]):
                raise SpecError("push_aside: no room for the hand between the target and its guard")
    return [ObjectPlacement(n, float(p[0]), float(p[1]), yaw) for n, p, _, yaw, _ in placed]


@lru_cache(maxsize=4)
def load_default_library(path: str | None = None) -> tuple[dict, ...]:
    """The instruction library shipped in data/instructions.jsonl (or a user's own JSONL)."""
    from seawave_sim.instructions.library import load_library

    src = path or str(resources.files("seawave_sim") / "data" / "instructions.jsonl")
    return tuple(load_library(src))


_SUPPORTED: dict[int, tuple] = {}


def _supported(library) -> tuple:
    """The library's entries whose target can still do their skill (a library written before a
    skill was taken from an object keeps working; such rows are never drawn)."""
    key = id(library)
    if key not in _SUPPORTED or _SUPPORTED[key][0] is not library:
        from seawave_sim.catalog import load_catalog

        cat = load_catalog()
        rows = tuple(e for e in library if not e.get("target") or e["target"] not in cat
                     or e["skill"] in cat.get(e["target"]).skills)
        _SUPPORTED[key] = (library, rows)
    return _SUPPORTED[key][1]


def skills_with_instructions(library, level: int, split: str, skills) -> list[str]:
    have = {e["skill"] for e in _supported(library) if e["level"] == level and e["split"] == split}
    return [s for s in skills if s in have]


def sample_episode(
    seed: int,
    level: int = 1,
    skills=None,
    variant: str = "standard",
    object_set: str = DEFAULT_OBJECT_SET,
    camera: Camera = Camera(),
    split: str = "train",
    library=None,
    skill: str | None = None,
) -> EpisodeSpec:
    """A random episode: instruction, skill, target, scene. The same arguments give the same episode.

    The skill is drawn uniformly from `skills` (those with instructions at this level and split)
    unless `skill` fixes it (the benchmark protocol balances skills itself).

    As in the paper, the instruction comes first (drawn from the library's `split`: "train" for
    demonstrations, "test" for evaluation) and the scene is generated for it: its target (and
    Move-A-near-B reference) plus distractors that cannot be confused with them. A level-4
    instruction describes its target relative to the scene it was written for, so its scene keeps
    those objects; the layout is re-sampled and kept only if the resolver still finds exactly
    the target in it (else the instruction's own layout is used). A scene whose target lacks the
    guards its skill needs (guards.missing_guards: a level-4 description's own layout with no room
    for them) is not used: another instruction is drawn, so a sweep cannot win it (after
    GUARD_REDRAWS draws the last is kept; none of the protocol's episodes needs that many).
    """
    from seawave_sim.instructions.library import draw_instruction
    from seawave_sim.scene import SKILLS

    check_choice("level", level, LEVELS)
    check_choice("variant", variant, VARIANTS)
    check_choice("split", split, ("train", "test"))
    skills = tuple(skills or SKILLS)
    for s in skills:
        check_choice("skill", s, SKILLS)
    lib = _supported(library if library is not None else load_default_library())
    available = skills_with_instructions(lib, level, split, skills)
    if not available:
        raise SpecError(
            f"the instruction library has no level-{level} {split} instructions for skills {list(skills)}"
            + (" (levels 3 and 4 name a target object: door skills have none)" if level >= 3 else "")
        )
    rng = np.random.default_rng(seed)
    drawn = str(rng.choice(available))  # drawn either way, so a fixed skill keeps the same scene stream
    if skill is not None:
        check_choice(f"skill (level-{level} {split} instructions exist for)", skill, available)
    skill = get_skill(skill or drawn)
    for attempt in range(GUARD_REDRAWS):
        suffix = f"/{attempt}" if attempt else ""  # attempt 0: the draw made before redraws existed
        entry = draw_instruction(list(lib), level, skill.name, split, random.Random(f"seawave-episode-{seed}{suffix}"))
        scene = layout_scene(entry, rng, variant, object_set, camera, seed)
        if level < 2 or skill.needs_door or not _missing_guards(scene, skill.name, entry["target"]):
            break
    return EpisodeSpec(
        level=level,
        skill=skill.name,
        target=None if skill.needs_door else entry["target"],
        reference=entry.get("reference") if skill.needs_reference else None,
        scene=scene,
        instruction=entry["instruction"],
        instruction_id=entry["id"],
        variant=variant,
    )


def _missing_guards(scene: SceneSpec, skill: str, target: str) -> list[str]:
    names = [o.name for o in scene.objects]
    return guards.missing_guards(skill, [[o.x, o.y] for o in scene.objects], [footprint(n) for n in names],
                                 names.index(target))


def layout_scene(entry: dict, rng: np.random.Generator, variant: str, object_set: str, camera: Camera, seed: int) -> SceneSpec:
    """A scene for one instruction entry (library row or user episode): table, lighting, target
    and reference, distractors that cannot be confused with them, a collision-free layout."""
    from seawave_sim.instructions.library import compatible_distractors, fits_scene

    level, skill = entry["level"], get_skill(entry["skill"])
    table = str(rng.choice(table_ids("unseen" if variant == "unseen_background" else "train")))
    lighting = sample_lighting(variant, rng)
    n = n_objects(level, variant, rng)
    if skill.name in guards.DECOYED and level >= 2:
        n = max(n, 4)  # target and decoy, each with its lane guard (seawave_sim/guards.py)
    door, t_idx = None, None
    if skill.needs_door:
        door = DoorPlacement(float(rng.uniform(*DOOR_X)), float(rng.uniform(*DOOR_Y)),
                             math.radians(float(rng.uniform(*DOOR_START_DEG))))
        base: list[str] = []
        n -= 1  # at level 1 the cabinet is the one object
    else:
        base = [entry["target"]] + ([entry["reference"]] if skill.needs_reference else [])
        if level == 4 and entry.get("scene"):  # the objects the description was written against
            base += [o["name"] for o in entry["scene"]["objects"] if o["name"] not in base]
        t_idx = 0
    pool = [p for p in compatible_distractors(entry, object_set=object_set) if p not in base]
    k = max(n - len(base), 0)
    extra = [str(p) for p in rng.choice(pool, size=min(k, len(pool)), replace=False)]
    names = base + extra
    if skill.name in guards.GUARDED and level >= 2:
        names = _with_guard(names, entry, skill.name, pool, rng)
    if skill.name in guards.DECOYED and level >= 2 and len(names) >= 4:
        names = _with_decoy(names, entry, skill.name, pool, rng)

    def make(objects) -> SceneSpec:
        return SceneSpec(table=table, objects=tuple(objects), door=door, lighting=lighting, camera=camera, seed=seed)

    for attempt in range(30):  # a crowded draw can fail to fit: redraw the layout (deterministically)
        try:
            scene = make(place_objects(names, rng, skill.name, door, t_idx))
        except SpecError:
            if len(names) > len(base) and attempt >= 10:
                names = names[:-1]  # drop a distractor rather than fail the episode
            continue
        if level < 4 or not entry.get("scene") or fits_scene(entry, scene):
            return scene
    if level == 4 and entry.get("scene"):
        own = {o["name"]: ObjectPlacement(o["name"], o["x"], o["y"], o["yaw"]) for o in entry["scene"]["objects"]}
        for _ in range(30 if len(names) > len(own) else 0):  # the description's layout, guards added to it
            try:
                scene = make(place_objects(names, rng, skill.name, door, t_idx, fixed=own))
            except SpecError:
                continue
            if fits_scene(entry, scene):
                return scene
        return make(own.values())
    raise SpecError(f"could not lay out a scene for {entry.get('id', entry['skill'])!r}")


def _with_guard(names: list[str], entry: dict, skill: str, pool: list[str], rng: np.random.Generator) -> list[str]:
    """Put a distractor of the height a guard needs (guards.guard_height_range) right after the
    target, where it becomes the first guard: one of the scene's own if one fits, else one in
    place of the first free distractor (level 4: added, its objects are the description's)."""
    from seawave_sim.catalog import load_catalog

    cat = load_catalog()
    lo, hi = guards.guard_height_range(skill, cat.get(names[0]).height)
    ok = [n for n in names[1:] if lo <= cat.get(n).height <= hi and guards.stands_still(cat.get(n))]
    if ok:
        return [names[0], ok[0]] + [n for n in names[1:] if n != ok[0]]
    g = guards.pick_guard(entry, skill, cat.get(names[0]).height, [p for p in pool if p not in names], rng, cat, exclude=names)
    if g is None:
        return names
    fixed = entry["level"] == 4 and entry.get("scene")
    return [names[0], g] + (names[1:] if fixed else names[2:])


def _with_decoy(names: list[str], entry: dict, skill: str, pool: list[str], rng: np.random.Generator) -> list[str]:
    """Make names[2] a decoy (an object that can do the skill, stands still and, for knock_over, is
    about as tall as the target: guards.decoy_height_range) and names[3] a guard of the height it
    needs: the scene's own objects where they fit, else from the pool (the catalog where the pool
    has too few) in place of a free distractor (level 4: added, its objects are the description's)."""
    from seawave_sim.catalog import load_catalog

    cat = load_catalog()
    fixed = entry["level"] == 4 and entry.get("scene")
    head, rest = names[:2], names[2:]

    def swap_in(pick: str | None, fits, slot: int) -> bool:
        nonlocal rest
        have = [n for n in rest[slot:] if fits(cat.get(n))]
        if have:
            rest = rest[:slot] + [have[0]] + [n for n in rest[slot:] if n != have[0]]
            return True
        if pick is None:
            return False
        rest = rest[:slot] + [pick] + (rest[slot:] if fixed else rest[slot + 1:])
        return True

    lo, hi = guards.decoy_height_range(skill, cat.get(names[0]).height)

    def decoy_ok(o) -> bool:
        return skill in o.skills and guards.stands_still(o) and lo <= o.height <= hi

    unused = [p for p in pool if p not in names]
    spare = sorted(p for p in unused if decoy_ok(cat.get(p)))
    if len(spare) < guards.MIN_DECOY_CHOICES:  # too few in the object set: one decoy would recur in every scene
        avoid = set(entry.get("avoid_categories") or ())
        spare += sorted(i for i in cat.ids() if i not in names and i not in spare and i != entry.get("reference")
                        and cat.get(i).category not in avoid and decoy_ok(cat.get(i)))
    # as likely taller as shorter than the target, where both exist (a coin decides the side)
    h, up = cat.get(names[0]).height, rng.random() < 0.5

    def on_side(o) -> bool:  # within guards.HEIGHT_TIE of the target counts as either side
        return o.height >= h - guards.HEIGHT_TIE if up else o.height <= h + guards.HEIGHT_TIE

    if any(on_side(cat.get(p)) for p in [n for n in rest if decoy_ok(cat.get(n))] + spare):
        in_band = decoy_ok
        decoy_ok = lambda o: in_band(o) and on_side(o)  # noqa: E731
        spare = [p for p in spare if decoy_ok(cat.get(p))]
    if not swap_in(str(rng.choice(spare)) if spare else None, decoy_ok, 0):
        return names
    lo, hi = guards.guard_height_range(skill, cat.get(rest[0]).height)
    guard = guards.pick_guard(entry, skill, cat.get(rest[0]).height, [p for p in unused if p not in rest], rng, cat,
                              exclude=head + rest)
    swap_in(guard, lambda o: lo <= o.height <= hi and guards.stands_still(o), 1)
    return head + rest


def complete_episode(spec: EpisodeSpec, seed: int, object_set: str = DEFAULT_OBJECT_SET, camera: Camera = Camera()) -> EpisodeSpec:
    """A user's episode spec without a scene gets one generated for its target (deterministic in seed)."""
    if spec.scene is not None:
        return spec
    from seawave_sim.instructions.knowledge import category_group
    from seawave_sim.catalog import load_catalog

    avoid = []
    if spec.level >= 3 and spec.target:
        avoid = sorted(category_group(load_catalog().get(spec.target).category))
    entry = {"level": spec.level, "skill": spec.skill, "target": spec.target, "reference": spec.reference,
             "avoid_categories": avoid}
    scene = layout_scene(entry, np.random.default_rng(seed), spec.variant, object_set, camera, seed)
    return dataclasses.replace(spec, scene=scene)
