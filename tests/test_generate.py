"""seawave-generate: episodes -> LeRobotDataset, metadata, replay, card, resume, bad input."""

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from seawave_sim.datagen import ConfigError, GenerateConfig
from seawave_sim.datagen.generate import generate
from seawave_sim.datagen.hub import render_card
from seawave_sim.datagen.merge import merge_into, work_dir_for
from seawave_sim.datagen.replay import episode_records, replay_episode
from seawave_sim.datagen.shards import generate_shard

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def small(root, **kw) -> GenerateConfig:
    base = {"repo_id": "local/seawave_test", "root": str(root), "num_episodes": 2, "skills": ["pick", "knock_over"],
            "image_size": 64, "shard_size": 1, "progress": False}
    return GenerateConfig(**{**base, **kw})


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("gen") / "ds"
    summary = generate(small(root))
    return root, summary


def test_dataset_loads_with_lerobot_and_carries_tasks_and_metadata(dataset):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    root, summary = dataset
    ds = LeRobotDataset("local/seawave_test", root=root)
    assert ds.num_episodes == 2 and summary["episodes"] == 2
    assert set(ds.features) >= {"observation.images.front", "observation.state", "action"}
    assert ds.features["observation.images.front"]["dtype"] == "video"
    recs = episode_records(root)
    assert [r["episode_index"] for r in recs] == [0, 1] and [r["skill"] for r in recs] == ["pick", "knock_over"]
    frame = ds[0]
    assert frame["observation.images.front"].shape == (3, 64, 64)
    assert frame["task"] == recs[0]["instruction"] and frame["task"].startswith("pick ")
    last = ds[ds.num_frames - 1]
    assert last["task"] == recs[1]["instruction"] and int(last["episode_index"]) == 1
    assert sum(r["length"] for r in recs) == ds.num_frames
    assert not work_dir_for(root).exists()  # shards are cleaned up once merged


def test_replaying_recorded_actions_reproduces_the_outcome(dataset):
    root, _ = dataset
    for i in range(2):
        r = replay_episode(root, i)
        assert r.success and r.max_state_error < 1e-5


def test_dataset_card_reports_counts_and_citation(dataset):
    root, _ = dataset
    text = str(render_card(root, "user/seawave"))
    assert "**2 episodes**" in text and "| 1 | 1 | 1 | 2 |" in text  # level 1: one pick, one knock_over
    assert "task_categories:" in text and "data/*/*.parquet" in text
    assert "2306.11335" in text and "seawave-generate --repo_id=local/seawave_test" in text
    assert "| pick | 1 | " in text and "observation.images.front" in text


def test_resume_extends_and_a_rerun_adds_nothing(dataset, tmp_path):
    root, _ = dataset
    first = episode_records(root)
    import shutil

    copy = tmp_path / "ds"
    shutil.copytree(root, copy)
    s = generate(small(copy, num_episodes=3))
    recs = episode_records(copy)
    assert s["episodes"] == 3 and [r["slot"] for r in recs] == [0, 1, 2]
    assert [r["seed"] for r in recs[:2]] == [r["seed"] for r in first]  # old episodes untouched
    assert len(list(copy.rglob("*.mp4"))) == 3  # the old output's files are copied, not rewritten
    s = generate(small(copy, num_episodes=3))
    assert s["episodes"] == 3
    with pytest.raises(ConfigError, match="different settings"):
        generate(small(copy, num_episodes=3, seed=7))
    with pytest.raises(ConfigError, match="expert_orientation"):  # other actions: not the same dataset
        generate(small(copy, num_episodes=4, expert_orientation="commanded"))


def test_write_error_leaves_finished_episodes_readable_and_resumes(tmp_path, monkeypatch):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    calls = []
    real = LeRobotDataset.save_episode

    def failing(self, *a, **k):
        calls.append(1)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        return real(self, *a, **k)

    monkeypatch.setattr(LeRobotDataset, "save_episode", failing)
    cfg = small(tmp_path / "ds", skills=["knock_over"])
    with pytest.raises(OSError):
        generate(cfg)
    shards = sorted(work_dir_for(cfg.root_path).glob("shard-*"))
    assert len(shards) == 1
    assert LeRobotDataset("local/seawave_test", root=shards[0]).num_episodes == 1  # finished work is readable
    monkeypatch.setattr(LeRobotDataset, "save_episode", real)
    assert generate(cfg)["episodes"] == 2


def test_shards_merge_without_ray(tmp_path):
    cfg = small(tmp_path / "out", skills=["pick"])
    work = tmp_path / "work"
    work.mkdir()
    from dataclasses import asdict

    a = generate_shard(asdict(cfg), [1], str(work))
    b = generate_shard(asdict(cfg), [0], str(work))
    assert a["episodes"] == b["episodes"] == 1
    s = merge_into(cfg.root_path, cfg.repo_id, sorted(work.glob("shard-*")), cfg.identity())
    assert s["episodes"] == 2 and [r["slot"] for r in episode_records(cfg.root_path)] == [0, 1]


def test_unpacked_files_keep_one_per_shard_and_read_as_packed_ones(tmp_path):
    """The default merge copies each shard's mp4 and parquet (linear); LeRobot's packing rewrites the
    growing files per shard. Both layouts must give every episode the same frames, at its own offsets."""
    import torch
    from dataclasses import asdict

    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    cfg = small(tmp_path / "unused", skills=["pick", "knock_over"], num_episodes=3)
    work = tmp_path / "work"
    for slot in range(3):
        generate_shard(asdict(cfg), [slot], str(work))
    shards = sorted(work.glob("shard-*"))
    roots = {}
    for pack in (False, True):
        roots[pack] = tmp_path / f"ds_{pack}"
        merge_into(roots[pack], cfg.repo_id, shards, cfg.identity(), pack_files=pack)
    for pattern in ("videos/**/*.mp4", "data/**/*.parquet"):  # one camera: a file per shard vs one file
        assert [len(list(roots[p].glob(pattern))) for p in (False, True)] == [3, 1]
    unpacked, packed = (LeRobotDataset(cfg.repo_id, root=roots[p]) for p in (False, True))
    assert unpacked.num_frames == packed.num_frames
    ends = [0]
    for r in episode_records(roots[False]):
        ends.append(ends[-1] + r["length"])
    for i in sorted({*ends[:-1], *(e - 1 for e in ends[1:])}):  # first and last frame of every episode
        a, b = unpacked[i], packed[i]
        assert int(a["episode_index"]) == int(b["episode_index"])
        assert torch.equal(a["observation.images.front"], b["observation.images.front"])
        assert torch.equal(a["action"], b["action"]) and a["task"] == b["task"]
    # the episodes differ, so a frame read at the wrong offset would show
    assert not torch.equal(unpacked[0]["observation.images.front"], unpacked[ends[1]]["observation.images.front"])


@pytest.mark.parametrize("flag,msg", [
    ("--skills=[fly]", "unknown skill 'fly'"),
    ("--levels=[7]", "unknown level 7"),
    ("--fps=30", "--fps must be 10"),
    ("--num_episodes=0", "--num_episodes must be >= 1"),
    ("--repo_id=noslash", "--repo_id must look like"),
    ("--backend=ray", "needs Ray"),
    ("--expert_orientation=target", "--expert_orientation must be one of ['measured', 'commanded']"),
    ("--expert_noise=0.2", "--expert_noise must be in [0, 0.05] m per control step"),
])
def test_invalid_flags_fail_before_any_work(tmp_path, flag, msg):
    from seawave_sim.datagen.cli import main

    if flag == "--backend=ray":
        try:
            import ray  # noqa: F401
            pytest.skip("Ray is installed here")
        except ImportError:
            pass
    root = tmp_path / "never"
    with pytest.raises(ConfigError, match=msg.replace("[", r"\[")):
        generate(small(root, **_flag_kw(flag)))
    assert main([f"--root={root}", flag]) == 2
    assert not root.exists() and not work_dir_for(root).exists()


def test_refuses_a_root_that_is_not_ours_and_impossible_level_skill_sets(tmp_path):
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("keep me")
    with pytest.raises(ConfigError, match="not a seawave-generate dataset"):
        generate(small(other))
    assert (other / "notes.txt").read_text() == "keep me"
    with pytest.raises(ConfigError, match="door skills exist at levels 1-2 only"):
        generate(small(tmp_path / "x", levels=[3, 4], skills=["open_door", "close_door"]))


def test_unparsable_flags_exit_with_usage_error(tmp_path, capsys):
    from seawave_sim.datagen.cli import main

    assert main([f"--root={tmp_path / 'x'}", "--num_episodes=abc"]) == 2
    assert main([f"--root={tmp_path / 'x'}", "--no_such_flag=1"]) == 2
    assert "num_episodes" in capsys.readouterr().err and not (tmp_path / "x").exists()


def _flag_kw(flag):
    import draccus

    parsed = draccus.parse(config_class=GenerateConfig, args=[flag])
    return {k: getattr(parsed, k) for k in ("skills", "levels", "fps", "num_episodes", "repo_id", "backend",
                                             "expert_orientation", "expert_noise")}


def test_two_worker_processes_give_the_same_episodes(dataset, tmp_path):
    root, _ = dataset
    s = generate(small(tmp_path / "ds2", num_workers=2))
    assert s["episodes"] == 2
    assert [r["seed"] for r in episode_records(tmp_path / "ds2")] == [r["seed"] for r in episode_records(root)]
    # and the same motions, frame for frame (whether a plan depends on the plans before it in the same
    # process is tested in test_planning.py: these two episodes' plans are easy enough to agree anyway)
    assert any(r["plan_stats"]["segments_planned"] for r in episode_records(root))
    assert np.array_equal(_actions(tmp_path / "ds2"), _actions(root))


def _actions(root) -> np.ndarray:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    frames = LeRobotDataset("local/seawave_test", root=root).hf_dataset.with_format("numpy")
    return np.asarray(frames["action"])


def test_a_killed_worker_stops_the_run_with_a_resume_hint_and_the_rerun_resumes(tmp_path):
    import multiprocessing as mp
    import signal
    import threading

    from seawave_sim.datagen.shards import committed_shards

    cfg = small(tmp_path / "ds", num_workers=2, num_episodes=4, image_size=32)
    killed = []

    def kill_a_worker_after_the_first_shard():
        work, deadline = work_dir_for(cfg.root_path), time.time() + 300
        while time.time() < deadline and not killed:
            workers = [p for p in mp.active_children() if p.name.startswith("SpawnProcess")]  # not the Manager
            if workers and work.is_dir() and committed_shards(work):
                os.kill(workers[0].pid, signal.SIGKILL)
                killed.append(workers[0].pid)
            time.sleep(0.05)

    watcher = threading.Thread(target=kill_a_worker_after_the_first_shard, daemon=True)
    watcher.start()
    with pytest.raises(RuntimeError, match=r"exit code -9.*finished shards are kept: rerun the same command"):
        generate(cfg)
    watcher.join()
    assert killed and committed_shards(work_dir_for(cfg.root_path))  # the finished work survived
    s = generate(cfg)  # the same command
    assert s["episodes"] == 4 and len({r["seed"] for r in episode_records(tmp_path / "ds")}) == 4


def test_lerobot_train_act_runs_on_the_dataset(dataset, tmp_path):
    root, _ = dataset
    cmd = [str(BIN / "lerobot-train"), "--policy.type=act", "--dataset.repo_id=local/seawave_test",
           f"--dataset.root={root}", "--steps=2", "--batch_size=2", "--save_freq=2", "--num_workers=0",
           "--policy.push_to_hub=false", "--policy.device=cpu", "--wandb.enable=false",
           "--policy.pretrained_backbone_weights=null", "--policy.dim_model=32", "--policy.n_encoder_layers=1",
           "--policy.n_decoder_layers=1", "--policy.dim_feedforward=64", "--policy.chunk_size=5",
           "--policy.n_action_steps=5", f"--output_dir={tmp_path / 'run'}"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=REPO, check=False)
    assert p.returncode == 0, p.stderr[-3000:]
    assert (tmp_path / "run" / "checkpoints" / "last" / "pretrained_model" / "model.safetensors").is_file()


def test_push_to_hub_uses_lerobots_push_and_our_card(dataset, monkeypatch):
    from huggingface_hub import DatasetCard
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from seawave_sim.datagen import hub

    calls = []
    monkeypatch.setattr(LeRobotDataset, "push_to_hub", lambda self, **kw: calls.append(("lerobot", self.repo_id, kw)))
    monkeypatch.setattr(DatasetCard, "push_to_hub", lambda self, repo_id, **kw: calls.append(("card", repo_id, str(self))))
    root, _ = dataset
    hub.push(root, "user/seawave", private=True)
    assert [c[0] for c in calls] == ["lerobot", "card"]  # files first, then the SeaWave card replaces LeRobot's
    assert calls[0][1] == "user/seawave" and calls[0][2]["private"] is True
    assert calls[1][1] == "user/seawave" and "Expert success rate per skill" in calls[1][2]


def test_lerobot_dataset_viz_saves_a_recording(dataset, tmp_path):
    pytest.importorskip("rerun", reason="lerobot-dataset-viz needs lerobot[viz] (rerun-sdk)")
    root, _ = dataset
    cmd = [str(BIN / "lerobot-dataset-viz"), "--repo-id=local/seawave_test", f"--root={root}", "--episode-index=0",
           "--save=1", f"--output-dir={tmp_path}", "--num-workers=0"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=REPO, check=False)
    assert p.returncode == 0, p.stderr[-3000:]
    assert list(tmp_path.glob("*.rrd"))


def test_a_run_saved_before_a_setting_existed_resumes_with_its_default_and_refuses_another(tmp_path):
    import json

    from seawave_sim.datagen.generate import CONFIG_FILE, _state

    root = tmp_path / "ds"
    work = work_dir_for(root)
    work.mkdir(parents=True)
    old = small(root).identity()
    for key in ("wrist_camera", "expert_orientation"):  # keys added after datasets were made
        del old[key]
    (work / CONFIG_FILE).write_text(json.dumps(old))
    assert _state(root, work, small(root).identity()) == (set(), 0)  # resumes: no error, nothing done yet
    with pytest.raises(ConfigError, match=r"'expert_orientation': \('measured', 'commanded'\)"):
        _state(root, work, small(root, expert_orientation="commanded").identity())


def test_a_multi_level_dataset_made_before_the_layout_change_is_not_resumed(tmp_path):
    """Levels 2-4 are laid out differently since push_aside pairs and decoys: resuming would mix
    two layouts in one dataset. Level-1 datasets (laid out alike throughout) still resume."""
    import json

    from seawave_sim.datagen.generate import CONFIG_FILE, _state

    for levels, refused in (([1, 2], True), ([1], False)):
        root = tmp_path / f"ds{len(levels)}"
        work = work_dir_for(root)
        work.mkdir(parents=True)
        old = small(root, levels=levels).identity()
        del old["layout"]  # written before the key existed
        (work / CONFIG_FILE).write_text(json.dumps(old))
        if refused:
            with pytest.raises(ConfigError, match="lays levels 2-4 out differently.*another --root"):
                _state(root, work, small(root, levels=levels).identity())
        else:
            assert _state(root, work, small(root, levels=levels).identity()) == (set(), 0)


def test_a_dataset_demonstrated_by_an_earlier_expert_is_not_resumed(tmp_path):
    """The experts' grip waits were cut from 6 and 4 control steps to 1 (skills/base.py GRIP_SETTLE):
    resuming a dataset made before would mix two ways of demonstrating one scene."""
    import json

    from seawave_sim.datagen.generate import CONFIG_FILE, _state

    root = tmp_path / "ds"
    work = work_dir_for(root)
    work.mkdir(parents=True)
    old = small(root).identity()
    del old["expert"]  # written before the key existed
    (work / CONFIG_FILE).write_text(json.dumps(old))
    with pytest.raises(ConfigError, match=r"'expert': \('grip-waits-6', 'grip-settle-1'\).*demonstrate differently"):
        _state(root, work, small(root).identity())


def test_a_lagging_video_encoder_drops_no_frame(tmp_path, monkeypatch):
    """LeRobot's streaming encoder drops a frame when its queue stays full for 0.1 s; on a busy
    machine that happened about once in 3000 episodes and shifted the rest of that video by a frame.
    An encoder that starts 2 s late must still get every frame, and its video must hold them all."""
    from dataclasses import asdict

    import av
    from lerobot.datasets import video_utils

    run = video_utils._CameraEncoderThread.run

    def late(self):
        time.sleep(2.0)  # meanwhile the episode's frames arrive: more than LeRobot's default queue of 30
        run(self)

    monkeypatch.setattr(video_utils._CameraEncoderThread, "run", late)
    cfg = small(tmp_path / "unused", skills=["place"], image_size=32)  # about 40 steps
    summary = generate_shard(asdict(cfg), [0], str(tmp_path / "work"))
    shard = next((tmp_path / "work").glob("shard-*"))
    length = sum(r["length"] for r in episode_records(shard))
    assert summary["episodes"] == 1 and length > 30
    (video,) = (shard / "videos").rglob("*.mp4")
    with av.open(str(video)) as c:
        assert c.streams.video[0].frames == length


def test_a_video_missing_a_frame_is_refused(tmp_path, dataset, capsys):
    import shutil

    import pandas as pd

    from seawave_sim.datagen import check_videos
    from seawave_sim.datagen.shards import check_video_frames

    root, _ = dataset
    check_video_frames(root)  # the module's dataset is whole
    assert check_videos.main([f"--root={root}"]) == 0
    copy = tmp_path / "ds"
    shutil.copytree(root, copy)
    (part,) = (copy / "meta" / "episodes").rglob("*.parquet")
    eps = pd.read_parquet(part)
    eps.loc[eps["episode_index"] == 1, "length"] += 1  # the records now claim a step the video lacks
    eps.to_parquet(part)
    with pytest.raises(RuntimeError, match="frames for"):
        check_video_frames(copy)
    capsys.readouterr()
    assert check_videos.main([f"--root={copy}"]) == 1
    out = capsys.readouterr().out
    assert "observation.images.front" in out and "(episodes 1-1)" in out
    assert check_videos.main([f"--root={tmp_path / 'nothing'}"]) == 2
