"""Build, split, save, load and draw from the progressive instruction library (levels 1-4).

The paper's sizes: 80 / 240 / 858 / 2267 instructions, train 80 / 160 / 686 / 2041, rest test.
Level 1 test instructions are *seen*: the library stores them as test rows repeating the train
texts (flag `seen_in_train`). Levels 2-4 are split compositionally: the test rows are generated
after the train rows from test-only sentence frames and (levels 3-4) test-only descriptions, so
no test frame or description occurs in train (`overlap.py` reports it). Each grammar row records
its `frame` and `descriptions`.
"""

from __future__ import annotations

import dataclasses
import json
import math
import random
from dataclasses import dataclass, field
from pathlib import Path

from seawave_sim import footprints
from seawave_sim.catalog import Catalog, load_catalog, unknown_id_message
from seawave_sim.scene import (DOOR_SKILLS, LEVELS, SKILLS, EpisodeSpec, ObjectPlacement, SceneSpec,
                               SpecError, check_choice)

from .bootstrap import GrammarProposer, SeedPool, Task, run_level, skills_for_level
from .filters import Candidate, Filters
from .grammar import fix_punctuation, frames, load_seeds
from .knowledge import category_group, confusable
from .resolver import resolve

PAPER_SIZES = (80, 240, 858, 2267)
PAPER_TRAIN = (80, 160, 686, 2041)
REACH_X, REACH_Y = (0.25, 0.75), 0.35  # reachable table area in the robot base frame (m)
SAMPLE_X, SAMPLE_Y = (0.35, 0.65), 0.25  # where the built-in sampler puts objects
CLEARANCE = 0.03  # extra gap between sampled objects' footprints (m)


@dataclass
class BuildConfig:
    seed: int = 0
    object_set: str = "paper_train"
    tables: list[str] = field(default_factory=lambda: ["table_00"])
    level_sizes: list[int] = field(default_factory=lambda: list(PAPER_SIZES))
    train_sizes: list[int] = field(default_factory=lambda: list(PAPER_TRAIN))
    rouge_threshold: float = 0.7


def sample_scene(rng: random.Random, catalog: Catalog, n_objects: int,
                 tables: list[str] | tuple[str, ...] = ("table_00",),
                 object_set: str = "paper_train") -> SceneSpec:
    """Deterministic stand-in scene sampler (the simulator's generator may replace it)."""
    pool = [o.id for o in catalog.set(object_set)]
    if not 1 <= n_objects <= len(pool):
        raise SpecError(f"n_objects must be in 1..{len(pool)}, got {n_objects}")
    table = rng.choice(list(tables))
    for _ in range(200):
        ids = rng.sample(pool, n_objects)
        placed: list[ObjectPlacement] = []
        for oid in ids:
            for _ in range(100):
                x, y = rng.uniform(*SAMPLE_X), rng.uniform(-SAMPLE_Y, SAMPLE_Y)
                o = ObjectPlacement(oid, round(x, 4), round(y, 4), round(rng.uniform(-math.pi, math.pi), 4))
                if all(footprints.clear(footprints.placed(oid, o.x, o.y, o.yaw),
                                        footprints.placed(p.name, p.x, p.y, p.yaw), CLEARANCE) for p in placed):
                    placed.append(o)
                    break
        if len(placed) == n_objects:
            return SceneSpec(table=table, objects=tuple(placed), seed=rng.randrange(2**31))
    raise SpecError(f"could not place {n_objects} objects without overlap")


# ------------------------------------------------------------------------------------ building
def _level1(cat: Catalog, ids: list[str], size: int, rng: random.Random) -> list[Candidate]:
    frames = load_seeds()["level_1"]
    single, pairs = [], []
    for i in ids:
        o = cat.get(i)
        for s in o.skills:
            if s != "move_near":
                single.append(Candidate(1, s, i, frames[s].format(t=o.name), source="verb_noun"))
            else:
                pairs += [Candidate(1, s, i, frames[s].format(t=o.name, r=cat.get(j).name), reference=j,
                                    source="verb_noun")
                          for j in ids if j != i]
    doors = [Candidate(1, s, None, frames[s].format(t="door"), source="verb_noun") for s in DOOR_SKILLS]
    rng.shuffle(single)
    rng.shuffle(pairs)
    pairs = _in_both_orders(pairs, size - len(doors) - len(single))
    # every skill at least once, then singles, then move_near pairs
    first: dict[str, Candidate] = {}
    for c in doors + single + pairs:
        first.setdefault(c.skill, c)
    rest = [c for c in doors + single + pairs if c not in first.values()]
    out = list(first.values()) + rest
    if len(out) < size:
        raise SpecError(f"object set yields only {len(out)} level-1 instructions, need {size}")
    return out[:size]


def _in_both_orders(pairs: list[Candidate], n: int) -> list[Candidate]:
    """The shuffled move_near pairs regrouped so that each pair is followed by its swap (where the
    reference can be moved too), and the first `n` rows hold whole couples (an odd `n` with no
    one-way pair left leaves the last row alone). With one order per
    pair a policy can pass by learning which of two objects gets moved, never reading the names
    (series J: 93 % of level-1 pairs came in one order). The shuffle's order is kept, so the
    random stream, and with it every other row and the train/test split, is unchanged."""
    by_key = {(c.target, c.reference): c for c in pairs}
    units, used = [], set()
    for c in pairs:
        if (c.target, c.reference) in used:
            continue
        unit = [by_key[k] for k in ((c.target, c.reference), (c.reference, c.target)) if k in by_key]
        used.update((u.target, u.reference) for u in unit)
        units.append(unit)
    head, rest, room = [], [], max(n, 0)
    for unit in units:  # fill the rows taken with whole units, in shuffled order
        (head if len(unit) <= room else rest).append(unit)
        room -= len(unit) if len(unit) <= room else 0
    return [c for unit in head + rest for c in unit]


def build_library(cfg: BuildConfig | None = None, catalog: Catalog | None = None,
                  proposer=None) -> list[dict]:
    """The full library as JSON-ready dicts, deterministic in cfg.seed."""
    cfg = cfg or BuildConfig()
    cat = catalog or load_catalog()
    if len(cfg.level_sizes) != 4 or len(cfg.train_sizes) != 4:
        raise SpecError("level_sizes and train_sizes need 4 numbers (levels 1-4)")
    for lvl, (n, tr) in enumerate(zip(cfg.level_sizes, cfg.train_sizes), 1):
        if not 0 < tr <= n:
            raise SpecError(f"level {lvl}: train size {tr} must be in 1..{n}")
    ids = [o.id for o in cat.set(cfg.object_set)]
    proposer = proposer or GrammarProposer(cat)
    filters = Filters(cat, cfg.rouge_threshold)
    entries: list[dict] = []
    for level in LEVELS:
        rng = random.Random(f"seawave-instructions-{cfg.seed}-level{level}")
        if level == 1:
            cands = _level1(cat, ids, cfg.level_sizes[0], rng)
            if len(cands) < cfg.level_sizes[0]:
                raise SpecError(f"level 1: only {len(cands)} instructions (wanted {cfg.level_sizes[0]})")
            entries += _split(level, cands, cfg.train_sizes[0], rng, cat)
            continue
        skills = skills_for_level(level, cat, ids)
        sampler = _task_sampler(level, cat, ids, cfg, rng)
        n, n_train = cfg.level_sizes[level - 1], cfg.train_sizes[level - 1]
        held_out = {fix_punctuation(f) for s in skills for f in frames(level, s, "test")}
        train = run_level(level, n_train, skills, sampler, _for_split(proposer, "train", held_out), filters,
                          rng, pool=SeedPool(level, "train"), split="train")
        seen_frames = {fix_punctuation(f) for s in skills for f in frames(level, s, "train")}
        seen_frames |= {fix_punctuation(c.frame) for c in train if c.frame}
        seen_desc = {d for c in train for d in c.descriptions} if level >= 3 else set()
        test = run_level(level, n - n_train, skills, sampler, _for_split(proposer, "test", seen_frames, seen_desc),
                         filters, rng, pool=SeedPool(level, "test"), split="test")
        if len(train) < n_train or len(test) < n - n_train:
            raise SpecError(f"level {level}: only {len(train)} train / {len(test)} test instructions passed "
                            f"the filters (wanted {n_train} / {n - n_train}); use a larger object_set or a "
                            f"higher rouge_threshold (now {cfg.rouge_threshold})")
        entries += [_row(level, k, c, sp, cat) for k, (c, sp) in
                    enumerate([(c, "train") for c in train] + [(c, "test") for c in test])]
    return entries


def _for_split(proposer, split: str, forbidden_frames=frozenset(), exclude_descriptions=frozenset()):
    """The proposer restricted to one split's material (an LLM proposer has none to restrict)."""
    if hasattr(proposer, "for_split"):
        return proposer.for_split(split, forbidden_frames, exclude_descriptions)
    return proposer


def _task_sampler(level: int, cat: Catalog, ids: list[str], cfg: BuildConfig, rng: random.Random):
    def sample(skill: str) -> Task | None:
        if skill in DOOR_SKILLS:
            return Task(level, skill, None)
        if level == 4:
            scene = sample_scene(rng, cat, rng.choice((2, 3)), cfg.tables, cfg.object_set)
            names = [o.name for o in scene.objects if skill in cat.get(o.name).skills]
            if not names:
                return None
            t = rng.choice(names)
            ref = rng.choice([o.name for o in scene.objects if o.name != t]) if skill == "move_near" else None
            return Task(level, skill, t, ref, scene)
        t = rng.choice([i for i in ids if skill in cat.get(i).skills])
        ref = None
        if skill == "move_near":  # level 3 scenes keep one object per category: refs differ in it
            refs = [i for i in ids if i != t and (level == 2 or not confusable(cat.get(i), cat.get(t)))]
            ref = rng.choice(refs)
        return Task(level, skill, t, ref)
    return sample


def _split(level: int, cands: list[Candidate], n_train: int, rng: random.Random, cat: Catalog) -> list[dict]:
    order = list(range(len(cands)))
    rng.shuffle(order)
    train = set(order[:n_train])
    rows = []
    for i, c in enumerate(cands):
        rows.append(_row(level, len(rows), c, "train" if i in train else "test", cat))
    if level == 1:  # level-1 test instructions are the seen ones
        rows += [_row(1, len(rows) + k, c, "test", cat, seen=True) for k, c in enumerate(cands)]
    return rows


def _row(level: int, idx: int, c: Candidate, split: str, cat: Catalog, seen: bool = False) -> dict:
    cats = sorted(set().union(*(category_group(cat.get(i).category) for i in (c.target, c.reference) if i)))
    row = {"id": f"L{level}-{idx:04d}", "level": level, "skill": c.skill, "target": c.target,
           "reference": c.reference, "instruction": c.text, "split": split,
           "category": cat.get(c.target).category if c.target else None,
           # level 3 names only a function: a distractor of the same category would fit it too
           "avoid_categories": cats if level == 3 else [], "source": c.source}
    if c.frame and level >= 2:
        row["frame"] = fix_punctuation(c.frame)
        row["descriptions"] = list(c.descriptions)
    if seen:
        row["seen_in_train"] = True
    if c.scene is not None:
        row["scene"] = c.scene.to_dict()
    return row


# --------------------------------------------------------------------------------- save / load
def save_jsonl(entries: list[dict], path: str | Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", encoding="utf-8") as f:
        for e in entries:
            f.write(json.dumps(e, sort_keys=True, ensure_ascii=False) + "\n")


def load_library(path: str | Path) -> list[dict]:
    out = []
    for n, line in enumerate(Path(path).read_text(encoding="utf-8").splitlines(), 1):
        if line.strip():
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError as e:
                raise SpecError(f"{path}:{n}: not valid JSON: {e}") from e
    return out


def compatible_distractors(entry: dict, catalog: Catalog | None = None,
                           object_set: str = "paper_train") -> list[str]:
    """Objects a scene for this entry may add besides its target/reference."""
    cat = catalog or load_catalog()
    avoid = set(entry.get("avoid_categories") or [])
    keep = {entry.get("target"), entry.get("reference")}
    return [o.id for o in cat.set(object_set) if o.id not in keep and o.category not in avoid]


def draw_instruction(library: list[dict], level: int, skill: str | None = None, split: str = "train",
                     rng: random.Random | None = None, target: str | None = None,
                     scene: SceneSpec | None = None) -> dict:
    """A random library entry for level/split (and skill/target). With a scene, only entries that
    fit it: level 2-3 targets present (level 3 without same-category distractors), level 4 texts
    that the resolver maps to exactly the target in that scene."""
    check_choice("level", level, LEVELS)
    check_choice("split", split, ("train", "test"))
    if skill is not None:
        check_choice("skill", skill, SKILLS)
    rng = rng or random.Random()
    pool = [e for e in library if e["level"] == level and e["split"] == split
            and (skill is None or e["skill"] == skill) and (target is None or e["target"] == target)]
    if scene is not None:
        pool = [e for e in pool if fits_scene(e, scene)]
    if not pool:
        raise SpecError(f"no level-{level} {split} instruction for skill={skill!r} target={target!r}"
                        + (" in this scene" if scene is not None else ""))
    return rng.choice(pool)


def fits_scene(e: dict, scene: SceneSpec) -> bool:
    names = [o.name for o in scene.objects]
    if e["skill"] in DOOR_SKILLS:
        return scene.door is not None
    if e["target"] not in names or (e.get("reference") and e["reference"] not in names):
        return False
    if e["level"] == 3:
        cat = load_catalog()
        others = [n for n in names if n not in (e["target"], e.get("reference"))]
        return not any(cat.get(n).category in e.get("avoid_categories", ()) for n in others)
    if e["level"] == 4:
        res = resolve(e["instruction"], scene, e["skill"])
        return res.targets == (e["target"],) and (e["skill"] != "move_near" or res.references == (e["reference"],))
    return True


# ------------------------------------------------------------------------- user episode specs
def load_episode_specs(path: str | Path, catalog: Catalog | None = None) -> list[EpisodeSpec]:
    """Parse a JSONL file of episode specs (see README_SECTION.md); errors name the line."""
    cat = catalog or load_catalog()
    specs = []
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            specs.append(_episode(json.loads(line), cat))
        except json.JSONDecodeError as e:
            raise SpecError(f"{path}:{n}: not valid JSON: {e}") from e
        except SpecError as e:
            raise SpecError(f"{path}:{n}: {e}") from e
    return specs


def _episode(d: dict, cat: Catalog) -> EpisodeSpec:
    if not isinstance(d, dict):
        raise SpecError("each line must be a JSON object")
    allowed = {"level", "skill", "instruction", "target", "reference", "scene", "instruction_id", "variant"}
    extra = set(d) - allowed
    if extra:
        raise SpecError(f"unknown fields {sorted(extra)}; valid fields: {sorted(allowed)}")
    for k in ("level", "skill", "instruction"):
        if k not in d:
            raise SpecError(f"missing field {k!r}")
    spec = EpisodeSpec.from_dict(d)  # checks level, skill, variant and the scene's form
    door = spec.skill in DOOR_SKILLS
    if door and spec.target not in (None, "door"):
        raise SpecError(f"door skill {spec.skill} takes no target object (got {spec.target!r})")
    if door:
        spec = dataclasses.replace(spec, target=None)
    for role in ("target", "reference"):
        oid = getattr(spec, role)
        if oid is None or door:
            continue
        if oid not in cat:
            raise SpecError(f"{role}: " + unknown_id_message(oid, cat.objects))
    if not door:
        if spec.target is None:
            raise SpecError(f"skill {spec.skill} needs a target object")
        if spec.skill not in cat.get(spec.target).skills:
            from seawave_sim.skills import exclusion_reason  # measured exclusions say why

            why = exclusion_reason(spec.target, spec.skill)
            raise SpecError(f"object {spec.target!r} does not support {spec.skill}" + (f" ({why})" if why else "")
                            + f"; its skills: {', '.join(cat.get(spec.target).skills)}")
        if spec.skill == "move_near" and not spec.reference:
            raise SpecError("move_near needs a reference object (Move A near B)")
    if spec.scene is not None:
        _check_layout(spec, cat)
    return spec


def _check_layout(spec: EpisodeSpec, cat: Catalog) -> None:
    objs = spec.scene.objects
    for o in objs:
        if o.name not in cat:
            raise SpecError("scene object: " + unknown_id_message(o.name, cat.objects))
        if not (REACH_X[0] <= o.x <= REACH_X[1] and abs(o.y) <= REACH_Y):
            raise SpecError(f"impossible layout: {o.name} at ({o.x}, {o.y}) is off the reachable area "
                            f"x in [{REACH_X[0]}, {REACH_X[1]}], |y| <= {REACH_Y} (robot base frame, m)")
    for i, a in enumerate(objs):
        for b in objs[i + 1:]:
            if not footprints.clear(footprints.placed(a.name, a.x, a.y, a.yaw), footprints.placed(b.name, b.x, b.y, b.yaw)):
                dist = math.hypot(a.x - b.x, a.y - b.y)
                need = footprints.needed_distance(a.name, (a.x, a.y, a.yaw), b.name, (b.x, b.y, b.yaw))
                raise SpecError(f"impossible layout: {a.name} and {b.name} overlap (centres {dist:.3f} m "
                                f"apart; at these yaws they need >= {need:.3f} m along that line)")
    names = [o.name for o in objs]
    for role in ("target", "reference"):
        oid = getattr(spec, role)
        if oid and spec.skill not in DOOR_SKILLS and oid not in names:
            raise SpecError(f"{role} {oid!r} is not in the scene (objects: {', '.join(names)})")
