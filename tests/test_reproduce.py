"""`make reproduce`'s machinery: the resumable job runner, resuming training, log parsing, intervals."""

import json
import sys

import pytest

from seawave_sim.reproduce import train_or_resume
from seawave_sim.reproduce.curves import parse_losses
from seawave_sim.reproduce.jobs import Job, JobFailed, run_jobs
from seawave_sim.reproduce.pipeline import MODELS, ReproConfig, build_jobs, main
from seawave_sim.reproduce.report import newcombe


def _py(code: str) -> list[str]:
    return [sys.executable, "-c", code]


def test_jobs_run_in_dependency_order_and_skip_finished_ones(tmp_path):
    trace = tmp_path / "trace.txt"
    append = "import sys; open(sys.argv[1], 'a').write(sys.argv[2] + '\\n')"
    jobs = [Job("b", _py(append) + [str(trace), "b"], needs=("a",)),
            Job("a", _py(append) + [str(trace), "a"], cores=2),
            Job("c", _py(append) + [str(trace), "c"], needs=("a",))]
    run_jobs(jobs, tmp_path / "state", tmp_path / "logs", poll_s=0.05)
    order = trace.read_text().split()
    assert order[0] == "a" and sorted(order[1:]) == ["b", "c"]
    run_jobs(jobs, tmp_path / "state", tmp_path / "logs", poll_s=0.05)  # all done: nothing reruns
    assert trace.read_text().split() == order


def test_a_failed_job_stops_the_run_and_is_retried_next_time(tmp_path):
    flag = tmp_path / "ok"
    jobs = [Job("flaky", _py(f"import pathlib, sys; sys.exit(0 if pathlib.Path({str(flag)!r}).exists() else 3)")),
            Job("after", _py("pass"), needs=("flaky",))]
    with pytest.raises(JobFailed, match="flaky failed with exit code 3"):
        run_jobs(jobs, tmp_path / "state", tmp_path / "logs", poll_s=0.05)
    assert not (tmp_path / "state" / "after.done").exists()
    flag.touch()
    run_jobs(jobs, tmp_path / "state", tmp_path / "logs", poll_s=0.05)
    assert (tmp_path / "state" / "after.done").exists()


def test_unknown_dependencies_are_rejected_before_anything_runs(tmp_path):
    with pytest.raises(ValueError, match="unknown jobs"):
        run_jobs([Job("x", _py("pass"), needs=("nope",))], tmp_path / "s", tmp_path / "l")


def _fake_checkpoint(out, step):
    ts = out / "checkpoints" / f"{step:06d}" / "training_state"
    ts.mkdir(parents=True)
    (ts / "training_step.json").write_text(json.dumps({"step": step}))
    last = out / "checkpoints" / "last"
    if last.is_symlink():
        last.unlink()
    last.symlink_to(ts.parent.name)


def test_train_or_resume_finishes_resumes_or_restarts(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(train_or_resume.subprocess, "run",
                        lambda cmd, env: calls.append(cmd) or type("R", (), {"returncode": 0})())
    out = tmp_path / "run"
    fresh = ["lerobot-train", "--steps=100", f"--output_dir={out}"]
    out.mkdir()
    (out / "junk").write_text("interrupted before any checkpoint")
    assert train_or_resume.main([str(out), "--", *fresh]) == 0
    assert calls[-1] == fresh and not out.exists()  # restarted from scratch
    _fake_checkpoint(out, 50)
    train_or_resume.main([str(out), "--", *fresh])
    assert calls[-1][1] == "--resume=true" and calls[-1][2].endswith("last/pretrained_model/train_config.json")
    _fake_checkpoint(out, 100)
    n = len(calls)
    assert train_or_resume.main([str(out), "--", *fresh]) == 0 and len(calls) == n  # finished


def test_losses_are_parsed_from_lerobot_train_logs_and_resumes_overwrite():
    log = ("INFO ... step:50 smpl:2K ep:3 loss:1.5 grdn:2.0 loss_act:0.9 loss_scene:0.6\n"
           "INFO ... step:1K smpl:32K loss:0.5 loss_act:0.4 loss_scene:0.1\n"
           "junk line\n"
           "INFO ... step:50 smpl:2K loss:1.4 loss_act:0.8 loss_scene:0.6\n")  # resumed run re-logs 50
    curves = parse_losses(log)
    assert curves["loss_act"] == [(50, 0.8), (1000, 0.4)]
    assert curves["loss_scene"] == [(50, 0.6), (1000, 0.1)]


def test_steps_past_1000_come_from_the_progress_bar_not_the_rounded_log():
    log = ("Training:  35%|###       | 1050/3000 [09:39<18:46,  1.73step/s]INFO ... step:1K loss_act:0.58\r"
           "Training:  37%|###       | 1100/3000 [10:05<17:10,  1.84step/s]INFO ... step:1K loss_act:0.55\n")
    assert parse_losses(log)["loss_act"] == [(1050, 0.58), (1100, 0.55)]  # not one point at 1000
    resumed = ("\n$ lerobot-train ...\nruns/x: resuming from step 1000\n"
               "Training:   2%|#         | 50/2000 [00:35<18:26,  1.76step/s]INFO ... step:1K loss_act:0.5\n")
    assert parse_losses(log + resumed)["loss_act"] == [(1050, 0.5), (1100, 0.55)]  # its bar counts from 1000


def test_newcombe_interval_brackets_the_difference():
    d, lo, hi = newcombe(60, 95, 40, 95)
    assert d == pytest.approx(20 / 95)
    assert lo < d < hi and lo > 0  # 63% vs 42% over 95 episodes each is a real difference
    d, lo, hi = newcombe(50, 95, 47, 95)
    assert lo < 0 < hi


def test_pipeline_plans_every_model_with_the_same_data_and_budget():
    cfg = ReproConfig(output_dir="/tmp/x", steps=400, act_steps=120, batch_size=16)
    jobs = {j.name: j for j in build_jobs(cfg)}
    for m in MODELS:
        cmd = jobs[f"train_{m}"].command
        steps = 120 if m == "act" else 400  # ACT: the same training time, fewer of its 4x dearer steps
        assert f"--steps={steps}" in cmd and f"--save_freq={-(-steps // 3)}" in cmd  # 3 saves, the last at the end
        assert "--batch_size=16" in cmd and "--dataset.repo_id=local/seawave_reproduce_wrist" in cmd
        assert "--dataset.root=/tmp/x/dataset_wrist" in cmd and jobs[f"train_{m}"].needs == ("hand_only",)
        assert jobs[f"bench_{m}"].needs == (f"train_{m}", "bench_builtins")  # the blind floor comes from there
        bench = jobs[f"bench_{m}"].command
        assert bench[bench.index("--") - 2:bench.index("--")] == ["/tmp/x/bench/builtins", "--policies=blind"]
        assert jobs[f"train_{m}"].env["OMP_NUM_THREADS"] == "1"
    assert set(jobs["bench_merge"].needs) == {f"bench_{m}" for m in MODELS} | {"bench_builtins"}
    assert any("--policies=[expert,blind,random]" in a for a in jobs["bench_builtins"].command)


def test_camera_and_expert_flags_reach_the_generator_and_the_training_data():
    both = {j.name: j for j in build_jobs(ReproConfig(output_dir="/tmp/x", cameras="both", wrist_camera=False,
                                                      expert_orientation="measured"))}
    default = {j.name: j for j in build_jobs(ReproConfig(output_dir="/tmp/x"))}
    assert "--wrist_camera=false" in both["generate"].command and "--wrist_camera=true" in default["generate"].command
    assert "--expert_orientation=measured" in both["generate"].command
    assert "--expert_orientation=commanded" in default["generate"].command  # series S's expert
    # both cameras: no copy, the models read the generated dataset itself
    assert "hand_only" not in both and both["train_surfer"].needs == ("generate",)
    assert "--dataset.root=/tmp/x/dataset" in both["train_surfer"].command
    assert default["hand_only"].needs == ("generate",)
    assert default["hand_only"].command[-4:] == ["/tmp/x/dataset", "local/seawave_reproduce", "/tmp/x/dataset_wrist",
                                                 "local/seawave_reproduce_wrist"]


def test_hand_only_copy_drops_the_front_camera_and_keeps_frames_and_records(tmp_path):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from seawave_sim.datagen.config import GenerateConfig
    from seawave_sim.datagen.generate import generate
    from seawave_sim.reproduce import hand_only

    src, dst = tmp_path / "ds", tmp_path / "ds_wrist"
    generate(GenerateConfig(repo_id="local/two", root=str(src), num_episodes=2, skills=["push_front"],
                            image_size=32, wrist_camera=True, shard_size=1, progress=False).validate())
    assert len(list((src / "videos").rglob("*.mp4"))) == 4  # a file per shard and camera: the copy reads both
    dst.mkdir()
    (dst / "junk").write_text("an interrupted copy")  # removed, not refused
    assert hand_only.main([str(src), "local/two", str(dst), "local/two_wrist"]) == 0
    a, b = LeRobotDataset("local/two", root=src), LeRobotDataset("local/two_wrist", root=dst)
    assert "observation.images.front" in a.meta.features and "observation.images.front" not in b.meta.features
    assert b.meta.total_episodes == 2 and b.meta.total_frames == a.meta.total_frames
    last = a.meta.total_frames - 1
    for i in (0, last):  # the same frames, in the same order
        assert a[i]["episode_index"] == b[i]["episode_index"] and a[i]["task"] == b[i]["task"]
        assert (a[i]["observation.images.wrist"] - b[i]["observation.images.wrist"]).abs().max() < 1e-6
        assert (a[i]["action"] == b[i]["action"]).all()
    records = "meta/seawave_episodes.jsonl"
    assert (dst / records).read_text() == (src / records).read_text() and not (dst / "junk").exists()
    assert hand_only.main([str(tmp_path / "nope"), "x", str(dst), "y"]) == 2  # not a dataset: refused


def test_bad_options_fail_before_any_work(tmp_path, capsys):
    assert main([f"--output_dir={tmp_path}", "--models=[surfer,rt1]"]) == 2
    assert "rt1" in capsys.readouterr().err and not (tmp_path / "state").exists()
    with pytest.raises(SystemExit):  # argparse names the bad value
        main([f"--output_dir={tmp_path}", "--wrist_camera=maybe"])
    assert "expected true or false" in capsys.readouterr().err
    assert main([f"--output_dir={tmp_path}", "--cameras=front"]) == 2
    assert "not one of wrist, both" in capsys.readouterr().err
    assert main([f"--output_dir={tmp_path}", "--expert_orientation=planned"]) == 2
    assert "not one of commanded, measured" in capsys.readouterr().err
    assert main([f"--output_dir={tmp_path}", "--wrist_camera=false"]) == 2  # the hand-only copy needs the camera
    assert "--cameras=both" in capsys.readouterr().err and not (tmp_path / "state").exists()


def test_a_rerun_with_other_settings_is_refused_before_any_work(tmp_path, capsys):
    from dataclasses import asdict

    from seawave_sim.reproduce.pipeline import settings_clash

    cfg = ReproConfig(output_dir=str(tmp_path))
    assert settings_clash(cfg) is None  # a new folder
    (tmp_path / "reproduce_config.json").write_text(json.dumps(asdict(cfg)))
    assert settings_clash(ReproConfig(output_dir=str(tmp_path), publish_dir="docs")) is None  # the same run
    old = {k: v for k, v in asdict(cfg).items() if k != "cameras"}  # a run from before --cameras existed
    (tmp_path / "reproduce_config.json").write_text(json.dumps({**old, "steps": 3000}))
    assert main([f"--output_dir={tmp_path}"]) == 2
    err = capsys.readouterr().err
    assert "--steps: 3000 there, 4000 now" in err and "--cameras: '(not recorded)' there" in err
    assert "--episodes" not in err and not (tmp_path / "state").exists()


def test_training_runs_are_queued_longest_first_before_the_evaluations():
    jobs = build_jobs(ReproConfig(output_dir="/tmp/x"))
    names = [j.name for j in jobs]
    trains = [n for n in names if n.startswith("train_")]
    assert trains[0] == "train_act" and trains[-1] == "train_surfer_no_sp"
    assert max(names.index(t) for t in trains) < min(names.index(n) for n in names if n.startswith(("bench_", "curve_")))
    default = {j.name: j for j in jobs}["bench_surfer"].command
    full = {j.name: j for j in build_jobs(ReproConfig(output_dir="/tmp/x", eval_episodes=0))}["bench_surfer"].command
    assert "--n_episodes=32" in default and not any(a.startswith("--n_episodes") for a in full)


@pytest.mark.parametrize("module", ["train_or_resume", "curves", "merge", "hand_only"])
def test_stage_helpers_answer_help(module, capsys):
    import importlib

    main_of = importlib.import_module(f"seawave_sim.reproduce.{module}").main
    assert main_of(["--help"]) == 0 and f"python -m seawave_sim.reproduce.{module}" in capsys.readouterr().out
    assert main_of([]) == 2  # no arguments: usage on stderr, an error


def test_act_action_loss_is_drawn_in_the_loss_plot(tmp_path, monkeypatch):
    import matplotlib.axes

    from seawave_sim.reproduce import report

    drawn = []
    monkeypatch.setattr(matplotlib.axes.Axes, "plot", lambda ax, x, y, **kw: drawn.append((kw["label"], list(y))))
    logs = {"surfer": "INFO ... step:50 loss:1.5 loss_act:0.9 loss_scene:0.6\n",
            "act": "INFO ... step:50 loss:0.53 l1_loss:0.41 kld_loss:0.01\nINFO ... step:100 l1_loss:0.35\n"}
    report.plot_losses(logs, tmp_path / "losses.png")
    assert ("act (L1, not MSE)", [0.41, 0.35]) in drawn and ("surfer", [0.9]) in drawn


def test_a_checkpoint_run_reuses_the_builtins_blind_episodes_instead_of_rerunning_them(tmp_path, capfd):
    from seawave_sim.benchmark import cli
    from seawave_sim.reproduce import merge
    from seawave_sim.reproduce.pipeline import BIN

    small = ["--tasks=[level_2]", "--n_episodes=2", "--image_size=32", "--episode_length=6", "--batch_size=2",
             "--chart=false", "--use_async_envs=false"]
    builtins, run = tmp_path / "builtins", tmp_path / "run"
    assert cli.main(["--policies=[expert,blind]", *small, f"--output_dir={builtins}"]) == 0
    blind = [x for x in (builtins / "episodes.jsonl").read_text().splitlines() if '"policy": "blind"' in x]
    assert len(blind) == 2
    # the benchmark adds the floor itself (--floor defaults to true): it must find it done
    cmd = [str(BIN / "seawave-benchmark"), "--policies=[random]", *small, f"--output_dir={run}"]
    capfd.readouterr()
    assert merge.main([str(builtins), "--policies=blind", "--", *cmd]) == 0
    assert "merge: 2 episode records of blind copied" in capfd.readouterr().err
    lines = (run / "episodes.jsonl").read_text().splitlines()
    by_policy = {p: [x for x in lines if json.loads(x)["policy"] == p] for p in ("blind", "random", "expert")}
    assert by_policy["blind"] == blind  # the very records (their timings too): nothing rolled out again
    assert len(by_policy["random"]) == 2 and not by_policy["expert"]  # only blind was asked for
    results = json.loads((run / "results.json").read_text())["results"]
    assert set(results) == {"random", "blind"}  # the floor is still in the checkpoint's own table
    assert merge.main([str(builtins), "--policies=blind", "--", *cmd]) == 0  # a rerun copies nothing twice
    assert "merge: 0 episode records of blind copied" in capfd.readouterr().err
    assert (run / "episodes.jsonl").read_text().splitlines() == lines
    assert merge.main([str(builtins), "--policies=blind", "--"]) == 2  # no command: usage, an error


def test_combine_merges_two_seawave_datasets_and_renumbers_their_records(tmp_path, capsys):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from seawave_sim.datagen.config import GenerateConfig
    from seawave_sim.datagen.generate import generate
    from seawave_sim.reproduce import combine

    a, b, c, dst = (tmp_path / n for n in ("a", "b", "c", "ab"))
    for root, skill, seed, wrist in ((a, "push_front", 0, False), (b, "pick", 1, False), (c, "pick", 1, True)):
        generate(GenerateConfig(repo_id=f"local/{root.name}", root=str(root), num_episodes=2, skills=[skill],
                                image_size=32, seed=seed, wrist_camera=wrist, progress=False).validate())
    dst.mkdir()
    (dst / "junk").write_text("someone's folder")
    assert combine.main([str(dst), "local/ab", str(a), "local/a", str(b), "local/b"]) == 2  # not ours: kept
    assert "is not an interrupted merge" in capsys.readouterr().err and (dst / "junk").exists()
    (tmp_path / ".ab.seawave-combine").touch()  # what a merge into ab leaves when interrupted: redone
    assert combine.main([str(dst), "local/ab", str(a), "local/a", str(b), "local/b"]) == 0
    assert not (tmp_path / ".ab.seawave-combine").exists()
    da, db, ab = (LeRobotDataset(f"local/{r.name}", root=r) for r in (a, b, dst))
    assert ab.meta.total_episodes == 4 and ab.meta.total_frames == da.meta.total_frames + db.meta.total_frames
    first_b = da.meta.total_frames  # b's first frame follows a's last, as itself
    assert ab[first_b]["episode_index"] == 2 and ab[first_b]["task"] == db[0]["task"]
    assert (ab[first_b]["observation.images.front"] - db[0]["observation.images.front"]).abs().max() < 1e-6
    assert (ab[first_b]["action"] == db[0]["action"]).all()
    records = [json.loads(line) for line in (dst / "meta/seawave_episodes.jsonl").read_text().splitlines()]
    assert [r["episode_index"] for r in records] == [0, 1, 2, 3]
    assert [r["skill"] for r in records] == ["push_front"] * 2 + ["pick"] * 2 and not (dst / "junk").exists()
    # refused before any work: an odd argument list, a folder that is no dataset, the output as a source
    assert combine.main([str(dst), "local/ab", str(a)]) == 2
    assert combine.main([str(tmp_path / "x"), "x", str(a), "local/a", str(tmp_path / "nope"), "y"]) == 2
    assert "nope is not a LeRobot dataset" in capsys.readouterr().err and not (tmp_path / "x").exists()
    assert combine.main([str(a), "local/a", str(a), "local/a", str(b), "local/b"]) == 2
    assert "also a source" in capsys.readouterr().err
    # a source whose video lost a frame (here: its records claim one step more than the video holds)
    import shutil

    import pandas as pd

    bad = tmp_path / "bad"
    shutil.copytree(b, bad)
    (part,) = (bad / "meta" / "episodes").rglob("*.parquet")
    eps = pd.read_parquet(part)
    eps.loc[eps["episode_index"] == 0, "length"] += 1
    eps.to_parquet(part)
    assert combine.main([str(tmp_path / "x"), "x", str(a), "local/a", str(bad), "local/b"]) == 2
    assert "lost frames" in capsys.readouterr().err
    # LeRobot's merge refuses sources whose features differ (c also records the hand camera)
    assert combine.main([str(tmp_path / "ac"), "local/ac", str(a), "local/a", str(c), "local/c"]) != 0
