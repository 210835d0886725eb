"""The layout alone must not say which object is the target (seawave_sim/benchmark/layout_cues.py),
and push_aside's target and guard form a pair either of which the expert could push aside."""

from types import SimpleNamespace

import numpy as np
import pytest

from seawave_sim.benchmark import layout_cues as lc
from seawave_sim.guards import has_neighbour
from seawave_sim.skills.push import aside_direction

SIMPLE = ("nearest_hand", "most_central", "nearest_robot", "farthest_robot")


@pytest.fixture(scope="module")
def table():
    return lc.audit(levels=(2, 3), n=200)  # the protocol's own episodes: deterministic


def pooled(table, skill):
    rows = [table[level][skill] for level in table if skill in table[level]]
    n = sum(r["n"] for r in rows)
    return n, {k: sum(r[k] * r["n"] for r in rows) / n for k in ("chance", *lc.RULES)}


@pytest.mark.parametrize("skill", ["pick", "place", "move_near", "push_aside"])
def test_no_simple_layout_rule_finds_the_target_well_above_chance(table, skill):
    n, row = pooled(table, skill)
    assert n >= 40
    for rule in SIMPLE:
        assert row[rule] <= row["chance"] + 0.15, (skill, rule, row)


def test_push_aside_target_is_not_singled_out_by_its_guard_or_the_hand(table):
    # Before the pair layout its target was the object nearest the hand in 78 % and 79 % of the
    # level-2 and level-3 episodes against 43 % chance; the guard beside it marks the pair, not the target.
    _, row = pooled(table, "push_aside")
    assert row["nearest_hand"] <= row["chance"] + 0.1, row
    assert row["band_beside"] <= 0.55, row


@pytest.mark.parametrize("skill", ["push_front", "knock_over"])
def test_a_lane_guard_does_not_single_out_the_target(table, skill):
    # Before the decoys "the object with another right behind it" was the target in 100 % of the
    # level-2 and 99-100 % of the level-3 episodes. Now a decoy stands as the target would, with its
    # own lane guard: layout rules can at best choose between the two.
    _, row = pooled(table, skill)
    for rule in lc.RULES:
        assert row[rule] <= 0.6, (skill, rule, row)


def test_decoyed_scenes_hold_a_decoy_with_a_clear_path_and_its_own_guard():
    from seawave_sim.benchmark.protocol import protocol_episodes
    from seawave_sim.footprints import footprint

    seen = 0
    for s in protocol_episodes("level_2", 80):
        if s.skill not in ("push_front", "knock_over"):
            continue
        seen += 1
        assert len(s.scene.objects) == 4
        xy = np.array([[o.x, o.y] for o in s.scene.objects])
        radii = [footprint(o.name).bounding_radius for o in s.scene.objects]
        fronts = [i for i in range(4) if has_neighbour(xy, radii, i, 0, 0.11, behind_only=True)]
        assert 0 in fronts and len(fronts) == 2, s.scene  # the target and one decoy, each guarded
        for i in fronts:  # nothing in either one's path ahead
            assert not [j for j in range(4) if j != i and xy[j, 0] > xy[i, 0] - radii[i]
                        and abs(xy[j, 1] - xy[i, 1]) < radii[i] + radii[j] + 0.05], s.scene
    assert seen >= 15


def test_the_audit_sees_a_planted_cue():
    objects = [SimpleNamespace(name="Mug", x=0.60, y=0.20), SimpleNamespace(name="Yogurt", x=0.40, y=0.0),
               SimpleNamespace(name="RubikCube", x=0.60, y=-0.20)]
    spec = SimpleNamespace(target="Yogurt", scene=SimpleNamespace(objects=objects))
    cues = lc.episode_cues(spec, lc.home_tcp_xy())
    assert cues["nearest_hand"] == 1.0 and cues["most_central"] == 1.0 and cues["farthest_robot"] == 0.0
    assert cues["lane_behind"] == pytest.approx(1 / 3)  # no object has one behind it: a uniform guess


def test_aside_direction_pushes_away_from_the_neighbour_else_towards_the_middle():
    radii = [0.04, 0.04, 0.04]
    pair = np.array([[0.5, 0.10], [0.5, -0.05], [0.35, 0.25]])  # the third is out of the band
    assert aside_direction(pair, radii, 0) == 1.0  # outwards, away from its guard
    assert aside_direction(pair, radii, 1) == -1.0  # and the guard, were it asked for, the other way
    alone = np.array([[0.5, 0.10], [0.35, 0.25]])
    assert aside_direction(alone, radii[:2], 0) == -1.0


def test_generated_push_aside_pairs_keep_the_push_side_clear():
    from seawave_sim.benchmark.protocol import protocol_episodes
    from seawave_sim.footprints import footprint

    specs = [s for s in protocol_episodes("level_2", 120) if s.skill == "push_aside"]
    outward = 0
    for s in specs:
        xy = np.array([[o.x, o.y] for o in s.scene.objects])
        radii = [footprint(o.name).bounding_radius for o in s.scene.objects]
        d = aside_direction(xy, radii, 0)  # the target is the scene's first object
        outward += d * xy[0, 1] > 0
        ahead = [j for j in range(1, len(xy)) if abs(xy[j, 0] - xy[0, 0]) < radii[0] + radii[j] + 0.05
                 and (xy[j, 1] - xy[0, 1]) * d > 0]
        assert not ahead, s.scene
        assert abs(xy[0, 1]) <= 0.18
    assert len(specs) >= 10 and 0 < outward < len(specs)  # both directions occur


def test_the_expert_pushes_a_target_outwards_away_from_its_guard():
    """Physics: a pair whose target is pushed away from the middle; the target moves >= 10 cm that
    way, its guard stays put, and the episode is a clean success."""
    from seawave_sim.env import SeaWaveEnv
    from seawave_sim.policies import ScriptedExpert
    from seawave_sim.scene import Camera, EpisodeSpec, ObjectPlacement, SceneSpec

    objs = (ObjectPlacement("RubikCube", 0.50, 0.12, 0.0), ObjectPlacement("Yogurt", 0.50, -0.02, 0.0))
    spec = EpisodeSpec(level=2, skill="push_aside", target="RubikCube", instruction="push the cube aside",
                       scene=SceneSpec(table="table_00", objects=objs, camera=Camera(16, 16)))
    env = SeaWaveEnv(level=2, image_size=16, episode_specs=[spec])
    try:
        obs, _ = env.reset(options={"episode_spec": spec})
        guard0 = env.sim.object_pos(1).copy()
        expert = ScriptedExpert(env)
        for _ in range(150):
            obs, _, term, trunc, info = env.step(expert.act(obs))
            if term or trunc:
                break
        moved = env.sim.object_pos(0)[:2] - env.sim.initial_object_pos[0][:2]
        assert moved[1] >= 0.10, moved
        assert np.linalg.norm(env.sim.object_pos(1)[:2] - guard0[:2]) < 0.01
        assert info["is_success"], env.episode_record
    finally:
        env.close()


def test_missing_guards_names_what_a_layout_lacks():
    from seawave_sim.guards import missing_guards

    r = [0.03, 0.03, 0.03, 0.03]
    target, lane, decoy, decoy_lane = [0.50, 0.0], [0.34, 0.0], [0.50, 0.16], [0.34, 0.16]
    assert missing_guards("push_front", [target, lane, decoy, decoy_lane], r, 0) == []
    assert missing_guards("push_front", [target, [0.34, -0.2], decoy, decoy_lane], r, 0) == ["lane"]
    assert missing_guards("push_front", [target, lane, decoy, [0.30, 0.30]], r, 0) == ["decoy"]
    # knock_over's decoy doubles as its side guard; far off to the side it is neither
    assert missing_guards("knock_over", [target, lane, decoy, decoy_lane], r, 0) == []
    assert missing_guards("knock_over", [target, lane, [0.50, 0.28], [0.34, 0.28]], r, 0) == ["side"]
    assert missing_guards("push_aside", [target, [0.50, 0.14]], r[:2], 0) == []
    assert missing_guards("push_aside", [target, [0.30, 0.14]], r[:2], 0) == ["side"]
    assert missing_guards("pick", [target], r[:1], 0) == []


@pytest.mark.parametrize("task", ["level_4", "distractors"])
def test_every_guarded_protocol_target_has_its_guards(task):
    # Before the redraw, 8 of 16 knock_over and 9 of 16 push_front episodes of level 4 kept a
    # description's own layout with no guard (room for none): the blind program won 8 of 25 of those.
    from seawave_sim import guards
    from seawave_sim.benchmark.protocol import protocol_episodes
    from seawave_sim.footprints import footprint

    seen = 0
    for s in protocol_episodes(task, 96):
        if s.skill not in guards.GUARDED:
            continue
        names = [o.name for o in s.scene.objects]
        assert len(set(names)) == len(names), names  # a guard is never a second copy of an object
        xy = [[o.x, o.y] for o in s.scene.objects]
        radii = [footprint(n).bounding_radius for n in names]
        assert not guards.missing_guards(s.skill, xy, radii, names.index(s.target)), (s.instruction_id, s.scene)
        seen += 1
    assert seen >= 30


def test_knock_over_decoys_are_as_often_taller_as_shorter_and_vary():
    # Level 3 used to draw the same 9 cm glue stick as the decoy beside 21 cm bottles in all 15 of
    # its protocol episodes (the object set offers no other non-drink): "the taller front" was the target.
    from seawave_sim.benchmark.protocol import protocol_episodes
    from seawave_sim.catalog import load_catalog
    from seawave_sim.guards import HEIGHT_TIE

    cat = load_catalog()
    specs = protocol_episodes("level_3", 120, skills=["knock_over"])
    decoys = [s.scene.objects[2].name for s in specs]
    taller = sum(cat.get(s.target).height > cat.get(d).height + HEIGHT_TIE for s, d in zip(specs, decoys))
    shorter = sum(cat.get(s.target).height < cat.get(d).height - HEIGHT_TIE for s, d in zip(specs, decoys))
    assert len(set(decoys)) >= 8, decoys
    assert abs(taller - shorter) <= 0.2 * len(specs), (taller, shorter)
