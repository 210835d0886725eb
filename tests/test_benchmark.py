"""The benchmark protocol: fixed episodes, resumable runs, reports, and flags checked up front."""

import json

import pytest

from seawave_sim.benchmark import cli, protocol
from seawave_sim.benchmark.protocol import protocol_episodes, spec_hash, wilson
from seawave_sim.scene import SKILLS, SpecError

SMALL = ["--image_size=32", "--episode_length=6", "--batch_size=2", "--chart=false"]


def test_protocol_skill_mix_is_balanced_fixed_and_prefix_balanced():
    from collections import Counter

    from seawave_sim.scene_gen import load_default_library, skills_with_instructions

    lib = load_default_library()
    for task, n in (("level_1", 95), ("level_3", 95)):
        offered = skills_with_instructions(lib, int(task[-1]), "test", SKILLS)
        skills = [protocol.protocol_skill(task, k, offered) for k in range(n)]
        assert skills == [protocol.protocol_skill(task, k, offered) for k in range(n)]  # a pure function
        for m in (5, 17, n):  # any prefix: shares differ by at most one episode
            c = Counter(skills[:m])
            assert max(c.values()) - min(c.get(s, 0) for s in offered) <= 1, (task, m, c)
        assert set(skills) == set(offered)
        assert skills != [protocol.protocol_skill(task, k, offered, protocol_seed=1) for k in range(n)]
    # robustness scenarios: each level's own episodes are balanced (levels 3-4 offer no door skills)
    offered = {lv: skills_with_instructions(lib, lv, "test", SKILLS) for lv in (2, 3, 4)}
    eps = protocol_episodes("distractors", 48, image_size=32)
    for lv in (2, 3, 4):
        c = Counter(e.skill for e in eps if e.level == lv)
        assert sum(c.values()) == 16 and set(c) <= set(offered[lv])
        assert max(c.values()) - min(c.get(s, 0) for s in offered[lv]) <= 1, (lv, c)
    assert [e.skill for e in protocol_episodes("level_2", 8, image_size=32)] == \
           [protocol.protocol_skill("level_2", k, offered[2]) for k in range(8)]


def test_protocol_episodes_are_fixed_prefix_stable_and_balanced():
    a = [spec_hash(s) for s in protocol_episodes("level_2", 5)]
    assert a == [spec_hash(s) for s in protocol_episodes("level_2", 5)]
    assert a[:3] == [spec_hash(s) for s in protocol_episodes("level_2", 3)]
    assert a != [spec_hash(s) for s in protocol_episodes("level_2", 5, protocol_seed=1)]
    # the camera is a rendering choice: same episodes at any image size
    assert a == [spec_hash(s) for s in protocol_episodes("level_2", 5, image_size=64)]
    lights = protocol_episodes("changing_lights", 6)
    assert [s.level for s in lights] == [2, 3, 4, 2, 3, 4]
    assert {s.variant for s in lights} == {"changing_lights"}
    assert protocol.PAPER_EPISODES["level_1"] == 95 and protocol.PAPER_EPISODES["distractors"] == 120


def test_wilson_interval_matches_known_values():
    lo, hi = wilson(5, 10)
    assert lo == pytest.approx(0.2366, abs=1e-3) and hi == pytest.approx(0.7634, abs=1e-3)
    lo, hi = wilson(0, 10)
    assert lo == 0.0 and hi == pytest.approx(0.2775, abs=1e-3)
    lo, hi = wilson(71, 95)  # the paper's Surfer level 1
    assert lo < 71 / 95 < hi and hi - lo < 0.2


def test_protocol_instructions_come_from_the_test_split(tmp_path):
    from seawave_sim.scene_gen import load_default_library

    lib = load_default_library()
    split = {e["id"]: e["split"] for e in lib}
    eps = protocol_episodes("level_2", 4) + protocol_episodes("distractors", 3)
    assert all(split[s.instruction_id] == "test" for s in eps)
    # a user library: its (only) test entry is what the protocol draws
    row = dict(next(e for e in lib if e["level"] == 1 and e["split"] == "test" and e["skill"] == "pick"),
               id="L1-9999", instruction="a held-out phrasing")
    f = tmp_path / "lib.jsonl"
    f.write_text(json.dumps(row) + "\n")
    got = protocol.protocol_episode("level_1", 0, library=load_default_library(str(f)))
    assert got.instruction == "a held-out phrasing" and got.instruction_id == "L1-9999"
    with pytest.raises(SpecError, match="no level-2 test instructions"):
        protocol.protocol_episode("level_2", 0, library=load_default_library(str(f)))


@pytest.mark.parametrize(
    "flags, message",
    [
        (["--tasks=[level_9]"], "unknown SeaWave task 'level_9'.*all_levels"),
        (["--policies=[expert,/no/such/checkpoint]"], "neither a built-in.*config.json"),
        (["--policy.path=/no/such/ckpt"], "/no/such/ckpt"),
        (["--skills=[fly]"], "unknown skill 'fly'"),
        (["--n_episodes=0"], "n_episodes must be >= 1"),
        (["--episode_specs=BAD"], ":2: .*valid fields"),
        (["--episode_specs=/no/such.jsonl"], "no such file"),
    ],
)
def test_bad_flags_fail_clearly_before_any_episode(flags, message, tmp_path, capsys, monkeypatch):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"level": 1, "skill": "pick", "instruction": "pick the apple", "target": "Apple"}\n'
                   '{"level": 1, "skill": "pick", "instruction": "x", "bogus": 1}\n')
    monkeypatch.setattr(cli, "run_task", lambda *a, **k: pytest.fail("an episode ran"))
    flags = [f.replace("BAD", str(bad)) for f in flags]
    out = tmp_path / "out"
    assert cli.main([*flags, f"--output_dir={out}"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("seawave-benchmark: error:")
    assert __import__("re").search(message, err), err
    assert not out.exists()


def test_policy_path_flags_fold_into_policies():
    argv = cli._argv(["--policies=[expert]", "--policy.path=a/b", "--policy.path=c", "--n_episodes=3"])
    assert argv == ["--n_episodes=3", "--policies=[expert,a/b,c]"]


def _episodes(path):
    return [json.loads(x) for x in path.read_text().splitlines()]


def test_two_policies_meet_identical_episodes_and_rerun_resumes(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    args = ["--policies=[expert,random]", "--floor=false", "--tasks=[level_2,distractors]", "--n_episodes=2", *SMALL]
    assert cli.main([*args, f"--output_dir={a}"]) == 0
    assert cli.main([*args, f"--output_dir={b}", "--use_async_envs=false"]) == 0
    ra, rb = (json.loads((d / "results.json").read_text()) for d in (a, b))
    for task in ("level_2", "distractors"):
        eps = {(run, p): [(e["spec_hash"], e["instruction"]) for e in r["episodes"][p][task]]
               for run, r in (("a", ra), ("b", rb)) for p in ("expert", "random")}
        assert len(set(map(tuple, eps.values()))) == 1, eps  # same episodes: both runs, both policies
        for p in ("expert", "random"):  # and the same outcomes (random is seeded per episode)
            assert [(e["success"], e["steps"]) for e in ra["episodes"][p][task]] == \
                   [(e["success"], e["steps"]) for e in rb["episodes"][p][task]]
        s = ra["results"]["random"][task]
        assert {"n_episodes", "successes", "success_rate", "ci95"} <= set(s) and s["n_episodes"] == 2
    assert ra["results"]["expert"]["distractors"]["per_level"].keys() == {"level_2", "level_3"}
    md = (a / "results.md").read_text()
    assert "RT-1 *paper*" in md and "Unseen backgrounds" in md and "| expert |" in md
    assert "own simulator, objects, instructions and camera" in md and "not directly comparable" in md
    assert "Episodes per level: 2." in md and "2 episodes each" in md and "(n=2)" in md  # the real counts
    assert "## Per skill" in md and "### The paper's target-only condition" in md
    assert ra["protocol"]["skill_mix"]["level_2"] == {e["skill"]: 1 for e in ra["episodes"]["expert"]["level_2"]}
    rec = ra["episodes"]["expert"]["level_2"][0]
    assert {"paper_success", "physics_error", "mujoco_warnings", "disturbed", "fingerprint"} <= set(rec)
    assert rec["physics_error"] is None and rec["paper_success"] >= rec["success"]
    s = ra["results"]["expert"]["level_2"]
    assert set(s["per_skill"]) == {e["skill"] for e in ra["episodes"]["expert"]["level_2"]} and "paper" in s
    n_lines = len(_episodes(a / "episodes.jsonl"))
    assert n_lines == 8
    assert cli.main([*args, f"--output_dir={a}"]) == 0  # resume: nothing left to run
    assert len(_episodes(a / "episodes.jsonl")) == n_lines
    assert json.loads((a / "results.json").read_text())["results"] == ra["results"]


def test_resume_is_keyed_by_the_policy_fingerprint(tmp_path, monkeypatch):
    out = tmp_path / "o"
    args = ["--policies=[random]", "--floor=false", "--tasks=[level_2]", "--n_episodes=2", *SMALL,
            "--use_async_envs=false", f"--output_dir={out}"]
    assert cli.main(args) == 0
    assert len(_episodes(out / "episodes.jsonl")) == 2
    assert cli.main(args) == 0  # same policy: reused
    assert len(_episodes(out / "episodes.jsonl")) == 2
    from seawave_sim.benchmark import policies

    monkeypatch.setattr(policies, "policy_fingerprint", lambda spec: "retrained")  # same label, new weights
    assert cli.main(args) == 0
    recs = _episodes(out / "episodes.jsonl")
    assert len(recs) == 4 and {r["fingerprint"] for r in recs[2:]} == {"retrained"}


def test_resume_is_keyed_by_the_mujoco_release(tmp_path, monkeypatch):
    """Episodes recorded under another MuJoCo release are rerun, not mixed into the table: the same
    episode's outcome can change between releases."""
    import mujoco

    out = tmp_path / "o"
    args = ["--policies=[random]", "--floor=false", "--tasks=[level_2]", "--n_episodes=2", *SMALL,
            "--use_async_envs=false", f"--output_dir={out}"]
    assert cli.main(args) == 0
    recs = _episodes(out / "episodes.jsonl")
    assert [r["setting"]["mujoco"] for r in recs] == [mujoco.__version__] * 2
    monkeypatch.setattr(mujoco, "__version__", "0.0.0-other")
    assert cli.main(args) == 0
    recs = _episodes(out / "episodes.jsonl")
    assert len(recs) == 4 and {r["setting"]["mujoco"] for r in recs[2:]} == {"0.0.0-other"}


def test_checkpoint_labels_resolve_last_and_fingerprints_follow_the_weights(tmp_path):
    from seawave_sim.benchmark.policies import check_policies, policy_fingerprint, policy_label

    def checkpoint(run, job, step, weights):
        d = tmp_path / run / "checkpoints" / step / "pretrained_model"
        d.mkdir(parents=True)
        (d / "config.json").write_text('{"type": "act"}')
        (d / "train_config.json").write_text(json.dumps({"job_name": job}))
        (d / "model.safetensors").write_bytes(weights)
        (tmp_path / run / "checkpoints" / "last").symlink_to(step)
        return tmp_path / run

    a = checkpoint("probe1", "surfer_cpu", "004000", b"weights-a")
    b = checkpoint("probe2", "surfer_cpu", "004000", b"weights-b")  # same preset, same step
    assert policy_label(str(a)) == "surfer_cpu@004000"  # the job and the real step, not "last"
    assert policy_label(str(a / "checkpoints" / "last")) == "surfer_cpu@004000"
    assert check_policies([str(a), str(b)]) == ["probe1:surfer_cpu@004000", "probe2:surfer_cpu@004000"]
    before = policy_fingerprint(str(a))
    assert before == policy_fingerprint(str(a / "checkpoints" / "last" / "pretrained_model"))
    (a / "checkpoints" / "004000" / "pretrained_model" / "model.safetensors").write_bytes(b"retrained")
    assert policy_fingerprint(str(a)) != before
    assert policy_fingerprint("expert") != policy_fingerprint("blind")


def test_expert_reaches_90_percent_on_level_1_under_the_protocol_seed(tmp_path):
    out = tmp_path / "bench"
    assert cli.main(["--policies=[expert]", "--floor=false", "--tasks=[level_1]", "--n_episodes=30",
                     "--image_size=32", f"--output_dir={out}"]) == 0
    r = json.loads((out / "results.json").read_text())["results"]["expert"]["level_1"]
    assert r["n_episodes"] == 30 and r["success_rate"] >= 0.9, r  # clean success
    assert (out / "results.png").stat().st_size > 1000


def test_episode_spec_file_replaces_generated_episodes(tmp_path):
    specs = protocol_episodes("level_3", 2, image_size=32)
    f = tmp_path / "eps.jsonl"
    f.write_text("".join(json.dumps({k: v for k, v in s.to_dict().items() if v is not None}) + "\n" for s in specs))
    out = tmp_path / "o"
    assert cli.main(["--policies=[random]", "--floor=false", f"--episode_specs={f}", f"--output_dir={out}", *SMALL,
                     "--use_async_envs=false"]) == 0
    r = json.loads((out / "results.json").read_text())
    assert r["protocol"]["tasks"] == ["level_3"]
    assert [e["spec_hash"] for e in r["episodes"]["random"]["level_3"]] == [spec_hash(s) for s in specs]
