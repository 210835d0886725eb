"""Instruction library: relations, resolver, filters, library sizes/splits, CLI, episode specs."""

import json
import math
import os
import random
import subprocess
import sys
from pathlib import Path

import pytest

from seawave_sim.catalog import load_catalog
from seawave_sim.instructions.filters import Candidate, Filters, NearDuplicateIndex, rouge_l
from seawave_sim.instructions.knowledge import names_in
from seawave_sim.instructions.library import (BuildConfig, build_library, draw_instruction,
                                              load_episode_specs, sample_scene, save_jsonl)
from seawave_sim.instructions.relations import (extreme, nearest, ordinal_from_left, relation,
                                                scene_relations, scene_views)
from seawave_sim.instructions.resolver import resolve
from seawave_sim.scene import SKILLS, ObjectPlacement, SceneSpec, SpecError

ROOT = Path(__file__).resolve().parents[1]


def scene(*objs):
    return SceneSpec(table="table_00", objects=tuple(ObjectPlacement(n, x, y) for n, x, y in objs))


# Apple front-left, Mug in the middle, SpringWater back-right (x forward, +y = robot's left); in
# the front image the same: Apple lowest and leftmost, SpringWater highest and rightmost.
S = scene(("Apple", 0.40, 0.20), ("Mug", 0.50, 0.00), ("SpringWater", 0.60, -0.22))


@pytest.fixture(scope="module")
def lib():
    return build_library(BuildConfig(seed=0))


# ------------------------------------------------------------------------------------ relations
def test_pair_relations():
    rel = scene_relations(S)
    assert len(rel) == 6
    a_w = rel[("Apple", "SpringWater")]
    assert a_w.rela == "LF" and a_w.dist == pytest.approx(100 * math.hypot(0.2, 0.42), abs=0.01)
    assert a_w.left and a_w.front and not a_w.right and not a_w.behind
    assert rel[("SpringWater", "Apple")].rela == "RB"
    assert rel[("Mug", "Apple")].rela == "RB" and rel[("Apple", "Mug")].holds("LF")
    assert rel[("SpringWater", "Mug")].holds("RB") and rel[("SpringWater", "Mug")].holds("behind")


def test_relations_follow_the_image_not_the_base_frame():
    """The camera looks over the robot's left shoulder: farther from the robot shows further left,
    so an object 6 cm to the robot's right of another can show clearly left of it in the image."""
    two = scene(("Mug", 0.40, 0.0), ("SpringWater", 0.62, -0.06))
    r = relation(two, "SpringWater", "Mug")
    assert r.rela == "RB" and r.left and not r.right and r.behind
    side = scene(("Mug", 0.5, 0.12), ("SpringWater", 0.5, -0.12))
    assert relation(side, "Mug", "SpringWater").left  # +y still shows left
    # in front of = nearer the camera AND lower in the image: a tall bottle cannot tower its way
    v = scene_views(S)
    assert v["Apple"].v > v["Mug"].v > v["SpringWater"].v and v["Apple"].ground < v["Mug"].ground


def test_nearest_ordinal_extremes():
    assert nearest(S, "Apple") == "Mug"
    assert nearest(S, "Mug") is None  # 22.4 cm vs 24.2 cm: too close to call
    assert ordinal_from_left(S) == ["Apple", "Mug", "SpringWater"]
    assert extreme(S, "front") == "Apple" and extreme(S, "back") == "SpringWater"
    assert extreme(S, "left") == "Apple" and extreme(S, "right") == "SpringWater"
    level = scene(("Apple", 0.45, 0.10), ("Mug", 0.55, 0.04))  # level in the image
    assert ordinal_from_left(level) is None and extreme(level, "left") is None


# ------------------------------------------------------------------------------------- resolver
@pytest.mark.parametrize("text, want", [
    ("Pick up the round object left of the blue cup.", ("Apple",)),
    ("Pick up the object to the left of the bottle with the blue cap.", ("Apple", "Mug")),
    ("Grab the object to the front-left of the blue cup.", ("Apple",)),
    ("Grab the one to the back-right of the blue cup.", ("SpringWater",)),
    ("Lift the thing to wash down a headache tablet with.", ("SpringWater",)),
    ("Lift the leftmost object.", ("Apple",)),
    ("Lift the second object from the left.", ("Mug",)),
    ("Lift the first object from the right.", ("SpringWater",)),
    ("Pick up the object closest to you.", ("Apple",)),
    ("Pick up the item farthest from you.", ("SpringWater",)),
    ("Pick up the tallest one.", ("SpringWater",)),
    ("Pick up the thing behind the red round object.", ("Mug", "SpringWater")),
    ("Pick up the item nearest to the red round object.", ("Mug",)),
    ("Pick up the red one.", ("Apple",)),
    ("Pick up the ceramic cup in front of the bottle with the blue cap.", ("Mug",)),
    ("Pick up the clear one.", ("Apple", "Mug", "SpringWater")),  # "clear" is no rendered colour
    ("Pick up the white bottle.", ("SpringWater",)),  # its white label and pale body could be called white
])
def test_resolver(text, want):
    assert sorted(resolve(text, S).targets) == sorted(want)


def test_resolver_move_near():
    r = resolve("Move the red round object next to the bottle with the blue cap.", S, "move_near")
    assert r.targets == ("Apple",) and r.references == ("SpringWater",)
    r = resolve("Bring the leftmost object close to the tallest one.", S, "move_near")
    assert r.targets == ("Apple",) and r.references == ("SpringWater",)


# -------------------------------------------------------------------------------------- filters
def test_rouge_and_near_duplicates():
    assert rouge_l("pick up the red apple", "pick up the red apple") == 1.0
    assert rouge_l("a b c d", "e f g h") == 0.0
    assert rouge_l("push the mug aside", "push the blue mug aside") == pytest.approx(2 * 4 / 9)
    idx = NearDuplicateIndex(0.7)
    idx.add(2, ("k",), "Please pick up the blue ceramic mug now.")
    assert idx.is_duplicate(2, ("k",), "Please pick up the blue mug now.")
    assert not idx.is_duplicate(2, ("k",), "Could you lift it off the table?")
    assert not idx.is_duplicate(2, ("other",), "Please pick up the blue mug now.")
    assert idx.is_duplicate(2, ("other",), "please pick up the blue ceramic mug now")  # exact text


def test_naming_filters():
    cat = load_catalog()
    f = Filters(cat)
    ok = Candidate(2, "pick", "Apple", "Please pick up the red apple.")
    assert f.reason(ok) is None
    assert "must name" in f.reason(Candidate(2, "pick", "Apple", "Please pick up the red fruit."))
    assert "must name" in f.reason(Candidate(2, "pick", "Apple", "Pick up the apple and the mug."))
    assert f.reason(Candidate(2, "open_door", None, "Open the cabinet door.")) is None
    assert f.reason(Candidate(3, "pick", "Apple", "Pick up the thing to bake into a pie.")) is None
    assert "must not name" in f.reason(Candidate(3, "pick", "Apple", "Pick up the apple for a pie."))
    assert "must not name" in f.reason(Candidate(3, "pick", "Apple", "Pick up the fruit next to the mugs."))
    l4 = Candidate(4, "pick", "Apple", "Pick up the round object left of the blue cup.", scene=S)
    assert f.reason(l4) is None
    amb = Candidate(4, "pick", "Apple", "Pick up the object left of the bottle with the blue cap.", scene=S)
    assert "resolver finds" in f.reason(amb)
    wrong = Candidate(4, "pick", "Apple", "Pick up the tallest one.", scene=S)
    assert "resolver finds ['SpringWater']" in f.reason(wrong)
    assert f.accept(ok) and not f.accept(ok)  # second time: duplicate
    assert f.rejected["near-duplicate"] == 1


# -------------------------------------------------------------------------------------- library
def test_sizes_and_splits(lib):
    n = {(lv, sp): 0 for lv in (1, 2, 3, 4) for sp in ("train", "test")}
    for e in lib:
        n[(e["level"], e["split"])] += 1
    assert [n[(lv, "train")] for lv in (1, 2, 3, 4)] == [80, 160, 686, 2041]
    sizes = [len({e["instruction"] for e in lib if e["level"] == lv}) for lv in (1, 2, 3, 4)]
    assert sizes[0] >= 80 and sizes[1:] == [240, 858, 2267]
    assert [n[(lv, "test")] for lv in (2, 3, 4)] == [80, 172, 226]
    ids = [e["id"] for e in lib]
    assert len(set(ids)) == len(ids) and all(i.startswith(f"L{e['level']}-") for i, e in zip(ids, lib))


def test_seen_and_unseen(lib):
    for lv in (1, 2, 3, 4):
        train = {e["instruction"] for e in lib if e["level"] == lv and e["split"] == "train"}
        test = {e["instruction"] for e in lib if e["level"] == lv and e["split"] == "test"}
        assert test
        if lv == 1:
            assert test <= train
        else:
            assert not test & train


def test_skills_and_forms(lib):
    cat = load_catalog()
    for lv in (1, 2):
        assert {e["skill"] for e in lib if e["level"] == lv} == set(SKILLS)
    obj_skills = set(SKILLS) - {"open_door", "close_door"}
    for lv in (3, 4):
        assert {e["skill"] for e in lib if e["level"] == lv} == obj_skills
    for e in lib:
        assert set(e) >= {"id", "level", "skill", "target", "instruction", "split"}
        if e["target"]:
            assert e["skill"] in cat.get(e["target"]).skills
        if e["level"] == 1:
            assert e["instruction"].split()[0].islower() and len(e["instruction"].split()) <= 8
        if e["level"] == 3:
            assert not names_in(e["instruction"], cat.ids())
            assert "scene" not in e and e["category"] in e["avoid_categories"]
        if e["skill"] == "move_near":
            assert e["reference"] and e["reference"] != e["target"]


def test_level1_move_near_pairs_come_in_both_orders(monkeypatch):
    """Each level-1 pair is asked both ways, so knowing which of two objects gets moved is not
    enough: the words must be read. The regrouping keeps every other row where it was."""
    from seawave_sim.instructions import library

    cat = load_catalog()
    ids = [o.id for o in cat.set("paper_train")]
    rows = library._level1(cat, ids, 80, random.Random("seawave-instructions-0-level1"))
    monkeypatch.setattr(library, "_in_both_orders", lambda pairs, n: pairs)
    before = library._level1(cat, ids, 80, random.Random("seawave-instructions-0-level1"))
    pairs = [(c.target, c.reference) for c in rows if c.skill == "move_near"]
    movable = {i for i in ids if "move_near" in cat.get(i).skills}
    assert len(rows) == 80 and len(pairs) == len(set(pairs)) == sum(c.skill == "move_near" for c in before)
    one_way = [(t, r) for t, r in pairs if r in movable and (r, t) not in pairs]
    assert len(one_way) <= 1 and (not one_way or one_way[0] == pairs[-1])  # an odd count leaves the last alone
    old_pairs = [(c.target, c.reference) for c in before if c.skill == "move_near"]
    assert sum((r, t) in old_pairs for t, r in old_pairs) < len(old_pairs) / 2  # what it was: mostly one way
    assert [c for c in rows if c.skill != "move_near"] == [c for c in before if c.skill != "move_near"]


def test_level4_resolves_to_target(lib):
    for e in (e for e in lib if e["level"] == 4):
        sc = SceneSpec.from_dict(e["scene"])
        assert not names_in(e["instruction"], [o.name for o in sc.objects])
        res = resolve(e["instruction"], sc, e["skill"])
        assert res.targets == (e["target"],), e
        if e["skill"] == "move_near":
            assert res.references == (e["reference"],), e


def test_draw_instruction(lib):
    rng = random.Random(0)
    e = draw_instruction(lib, 3, "pick", "test", rng)
    assert e["level"] == 3 and e["split"] == "test" and e["skill"] == "pick"
    assert draw_instruction(lib, 2, split="train", rng=rng, target="Mug")["target"] == "Mug"
    l4 = next(x for x in lib if x["level"] == 4 and x["skill"] == "pick")
    sc = SceneSpec.from_dict(l4["scene"])
    got = draw_instruction(lib, 4, "pick", l4["split"], rng, target=l4["target"], scene=sc)
    assert resolve(got["instruction"], sc).targets == (l4["target"],)
    with pytest.raises(SpecError, match="valid choices"):
        draw_instruction(lib, 5)
    with pytest.raises(SpecError, match="valid choices"):
        draw_instruction(lib, 2, "fly")
    with pytest.raises(SpecError, match="no level-2"):
        draw_instruction(lib, 2, "pick", target="Kettle")


def test_sample_scene_deterministic_and_valid():
    cat = load_catalog()
    a = sample_scene(random.Random(3), cat, 3, ["table_00", "table_01"])
    assert a == sample_scene(random.Random(3), cat, 3, ["table_00", "table_01"])
    for seed in range(30):
        sc = sample_scene(random.Random(seed), cat, 3)
        assert sc.table == "table_00" and len({o.name for o in sc.objects}) == 3
        for i, p in enumerate(sc.objects):
            assert 0.35 <= p.x <= 0.65 and -0.25 <= p.y <= 0.25 and p.name in cat.sets["paper_train"]
            for q in sc.objects[i + 1:]:
                from seawave_sim import footprints  # real footprints at their yaws, 3 cm apart
                assert footprints.gap(footprints.placed(p.name, p.x, p.y, p.yaw),
                                      footprints.placed(q.name, q.x, q.y, q.yaw)) >= 0.03 - 1e-9
    with pytest.raises(SpecError, match="n_objects"):
        sample_scene(random.Random(0), cat, 0)


def test_cli_deterministic(lib, tmp_path):
    """The exact command (as a module until the console script is installed), another hash seed."""
    out = tmp_path / "instructions.jsonl"
    env = dict(os.environ, PYTHONHASHSEED="123")
    proc = subprocess.run([sys.executable, "-m", "seawave_sim.instructions.cli", f"--output={out}", "--seed=0"],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "L4 2041 train / 226 test" in proc.stdout
    ref = tmp_path / "ref.jsonl"
    save_jsonl(lib, ref)
    assert out.read_text() == ref.read_text()
    rows = [json.loads(x) for x in out.read_text().splitlines()]
    assert all("scene" in r for r in rows if r["level"] == 4)


def test_bad_build_config():
    with pytest.raises(SpecError, match="train size"):
        build_library(BuildConfig(level_sizes=[80, 240, 858, 2267], train_sizes=[90, 160, 686, 2041]))
    with pytest.raises(SpecError, match="valid sets"):
        build_library(BuildConfig(object_set="nope"))
    from seawave_sim.instructions.cli import main
    assert main(["--output=/dev/null", "--backend=carrier-pigeon"]) == 2


# --------------------------------------------------------------------------------- episode specs
def _write(tmp_path, rows):
    p = tmp_path / "eps.jsonl"
    p.write_text("\n".join(r if isinstance(r, str) else json.dumps(r) for r in rows) + "\n")
    return p


GOOD = {"level": 4, "skill": "pick", "target": "Apple", "instruction": "Pick up the red round object.",
        "scene": {"table": "table_00", "objects": [{"name": "Apple", "x": 0.4, "y": 0.1, "yaw": 0.0},
                                                   {"name": "Mug", "x": 0.55, "y": -0.1}]}}


def test_episode_specs_ok(tmp_path):
    door = {"level": 1, "skill": "open_door", "instruction": "open door"}
    specs = load_episode_specs(_write(tmp_path, [GOOD, "", door]))
    assert len(specs) == 2 and specs[0].scene.objects[1].name == "Mug" and specs[1].target is None
    assert specs[0].scene.objects[0].yaw == 0.0 and specs[1].scene is None


@pytest.mark.parametrize("change, match", [
    ({"target": "Aple"}, r"eps.jsonl:2: target: unknown object 'Aple' \(did you mean 'Apple'"),
    ({"skill": "juggle"}, "eps.jsonl:2: unknown skill 'juggle'; valid choices"),
    ({"level": 7}, "eps.jsonl:2: unknown level 7; valid choices: 1, 2, 3, 4"),
    ({"skill": "knock_over"}, "does not support knock_over"),
    ({"scene": {"table": "t", "objects": [{"name": "Apple", "x": 0.4, "y": 0.1},
                                           {"name": "Mug", "x": 0.42, "y": 0.11}]}}, "impossible layout.*overlap"),
    ({"scene": {"table": "t", "objects": [{"name": "Apple", "x": 0.9, "y": 0.1}]}}, "impossible layout.*reachable"),
    ({"scene": {"table": "t", "objects": [{"name": "Mug", "x": 0.5, "y": 0.1}]}}, "not in the scene"),
    ({"scene": {"table": "t", "objects": [{"name": "Apple", "x": 0.4, "y": 0.1},
                                           {"name": "Teapot", "x": 0.6, "y": 0.1}]}}, "unknown object 'Teapot'.*valid ids"),
    ({"colour": "red"}, "unknown fields"),
])
def test_episode_specs_errors(tmp_path, change, match):
    bad = dict(GOOD, **change)
    with pytest.raises(SpecError, match=match):
        load_episode_specs(_write(tmp_path, [GOOD, bad]))


def test_episode_specs_bad_json(tmp_path):
    with pytest.raises(SpecError, match="eps.jsonl:1: not valid JSON"):
        load_episode_specs(_write(tmp_path, ["{level: 1"]))


def test_function_descriptions_respect_categories():
    """A function statement fits every object of a related category, so it is ambiguous then."""
    drinks = scene(("SpringWater", 0.4, 0.2), ("ADMilk", 0.6, -0.1), ("Mug", 0.5, 0.0))
    assert set(resolve("Lift the thing to wash down a headache tablet with.", drinks).targets) == {
        "SpringWater", "ADMilk"}
    assert resolve("Lift the bottle with the blue cap.", drinks).targets == ("SpringWater",)


def test_scene_summary_and_knowledge_access():
    from seawave_sim.instructions.knowledge import appearance, functions, names
    from seawave_sim.instructions.relations import scene_summary

    s = scene_summary(S)
    assert s["pairs"]["Apple->SpringWater"]["rela"] == "LF" and s["pairs"]["Apple->SpringWater"]["front"]
    assert s["nearest"]["Apple"] == "Mug" and s["order_from_left"] == ["Apple", "Mug", "SpringWater"]
    assert names("Mug")[0] == "mug" and len(functions("Mug")) >= 3
    assert appearance("SpringWater")["colors"]["cap"] == "blue" and appearance("Mug")["shape"] == "cup"
    with pytest.raises(SpecError, match="valid ids"):
        names("Teapot")
