"""scripts/compare_runs.py: the paired comparison docs/EXPERIMENTS.md quotes between two benchmark runs."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

import compare_runs  # noqa: E402

from seawave_sim.reproduce.report import newcombe  # noqa: E402


def _run(folder: Path, policy: str, outcomes: dict, size: int = 96, instruction=lambda k: f"pick thing {k[1]}"):
    folder.mkdir()
    with open(folder / "episodes.jsonl", "w") as f:
        for (task, ep), ok in outcomes.items():
            scene = {"camera": {"height": size, "width": size}, "objects": [{"name": f"Obj{ep}", "x": 0.1 * ep}]}
            f.write(json.dumps({"policy": policy, "task": task, "episode": ep, "level": int(task[-1]),
                                "instruction": instruction((task, ep)), "skill": "pick", "spec": {"scene": scene},
                                "success": ok, "paper_success": True}) + "\n")
    return folder


def test_paired_interval_and_test_on_known_tables(tmp_path, capsys):
    # A solves 30 of 40 level-1 episodes, B 10, always among A's: 20 discordant pairs, all A's
    a = {("level_1", i): i < 30 for i in range(40)}
    b = {("level_1", i): i < 10 for i in range(40)}
    ra, rb = _run(tmp_path / "a", "A@1", a), _run(tmp_path / "b", "blind", b, size=32)  # the camera may differ
    assert compare_runs.main([str(ra), str(rb)]) == 0
    row = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("| level_1"))
    assert "30/40" in row and "10/40" in row and "| 20 / 0 |" in row and row.endswith("| 0.000 |")
    d, lo, hi = compare_runs.paired_newcombe(10, 20, 0, 10)
    assert d == pytest.approx(0.5) and 0 < lo < d < hi < 1
    # the pairs' correlation narrows the interval against the unpaired one on the same counts
    _, ulo, uhi = newcombe(30, 40, 10, 40)
    assert hi - lo < uhi - ulo
    # with no correlation to use (B solves nothing) the paired interval is the unpaired one
    assert compare_runs.paired_newcombe(0, 12, 0, 28)[1:] == pytest.approx(newcombe(12, 40, 0, 40)[1:])
    # identical runs: no difference, symmetric interval, p = 1
    d, lo, hi = compare_runs.paired_newcombe(10, 0, 0, 30)
    assert d == 0 and lo == pytest.approx(-hi) and compare_runs.mcnemar_exact(0, 0) == 1.0
    assert compare_runs.mcnemar_exact(9, 2) == pytest.approx(0.0654, abs=1e-4)  # the notebook's Y1 vs blind, level 2


def test_different_episodes_and_bad_options_are_refused(tmp_path, capsys):
    a = {("level_1", i): True for i in range(4)}
    ra = _run(tmp_path / "a", "A", a)
    rb = _run(tmp_path / "b", "B", a, instruction=lambda k: "place thing")
    assert compare_runs.main([str(ra), str(rb)]) == 2
    assert "is not the same episode in both runs" in capsys.readouterr().err
    assert compare_runs.main([str(ra), str(ra), "--rule=strict"]) == 2
    assert "not one of ['clean', 'paper']" in capsys.readouterr().err
    assert compare_runs.main([str(ra), str(tmp_path / "none")]) == 2
    assert "no episodes.jsonl" in capsys.readouterr().err


def test_a_run_of_several_policies_needs_the_one_named(tmp_path, capsys):
    a = {("level_1", i): i < 3 for i in range(4)}
    floor = _run(tmp_path / "floor", "expert", {k: True for k in a})
    with open(floor / "episodes.jsonl", "a") as f:  # a floor run: expert and blind on the same episodes
        for line in (_run(tmp_path / "blind", "blind", {k: False for k in a}) / "episodes.jsonl").read_text().splitlines():
            f.write(line + "\n")
    ra = _run(tmp_path / "a", "A", a)
    assert compare_runs.main([str(ra), str(floor)]) == 2
    assert "name one with --policy_a / --policy_b" in capsys.readouterr().err
    assert compare_runs.main([str(ra), str(floor), "--policy_b=random"]) == 2
    assert "holds no policy 'random'; it holds ['blind', 'expert']" in capsys.readouterr().err
    assert compare_runs.main([str(ra), str(floor), "--policy_b=blind"]) == 0
    row = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("| level_1"))
    assert "3/4" in row and "0/4" in row and "| 3 / 0 |" in row


def test_several_runs_pool_in_pairs_and_one_floor_pairs_with_all(tmp_path, capsys):
    eps = range(4)
    a1 = _run(tmp_path / "a1", "A", {("level_1", i): i < 3 for i in eps})  # 3/4
    a2 = _run(tmp_path / "a2", "A2", {("level_1", i): i < 1 for i in eps})  # 1/4
    b1 = _run(tmp_path / "b1", "B", {("level_1", i): i < 2 for i in eps})  # 2/4
    b2 = _run(tmp_path / "b2", "B2", {("level_1", i): False for i in eps})  # 0/4
    assert compare_runs.main([f"{a1},{a2}", f"{b1},{b2}"]) == 0
    out = capsys.readouterr().out
    assert "A = A + A2, B = B + B2" in out and "8 paired episodes" in out
    row = next(line for line in out.splitlines() if line.startswith("| level_1"))
    assert "4/8" in row and "2/8" in row and "| 2 / 0 |" in row  # a1 beats b1 on episode 2, a2 beats b2 on 0
    assert compare_runs.main([f"{a1},{a2}", str(b2)]) == 0  # one floor, paired with both
    row = next(line for line in capsys.readouterr().out.splitlines() if line.startswith("| level_1"))
    assert "4/8" in row and "0/8" in row and "| 4 / 0 |" in row
    assert compare_runs.main([f"{a1},{a2}", f"{b1},{b2},{b1}"]) == 2
    assert "3 runs in RUN_B for 2 in RUN_A" in capsys.readouterr().err


BASELINES = Path(__file__).resolve().parents[1] / "docs" / "results" / "level1_baselines"


@pytest.mark.parametrize("episode_set, protocol_seed", [("protocol", 20231115), ("validation", 20231116)])
def test_committed_level1_baselines_are_the_current_protocol_episodes(episode_set, protocol_seed):
    """docs/results/level1_baselines pairs later runs with the preset and blind without retraining:
    valid only while the benchmark still plays these episodes (a protocol change must regenerate them)."""
    from seawave_sim.benchmark.protocol import PROTOCOL_SEED, protocol_episodes, spec_hash

    assert PROTOCOL_SEED == 20231115
    specs = protocol_episodes("level_1", 95, protocol_seed=protocol_seed, image_size=96)
    names = ("AK1s1000", "AE1s1000", "blind")  # the preset (12 000 steps), 10 000 steps, the floor
    runs = {name: compare_runs.load(str(BASELINES / f"{episode_set}_{name}.jsonl")) for name in names}
    for name, run in runs.items():
        assert sorted(run) == [("level_1", k) for k in range(95)], name
        stale = [k for k, spec in enumerate(specs) if run[("level_1", k)]["spec_hash"] != spec_hash(spec)]
        assert not stale, f"{name}: episodes {stale[:5]} are no longer the protocol's: rerun and recommit"
    solved = {name: sum(r["success"] for r in run.values()) for name, run in runs.items()}
    expected = {"protocol": {"AK1s1000": 53, "AE1s1000": 48, "blind": 14},
                "validation": {"AK1s1000": 49, "AE1s1000": 42, "blind": 11}}
    assert solved == expected[episode_set]  # the counts docs/EXPERIMENTS.md series AJ and AK quote
