"""What our commands say when something is wrong or missing (issue 13): the video decoder in one
line, seawave-replay's exactness check, one-line LLM backend errors and the per-source summary,
a clear error for a --policy.path folder that does not exist, outputs that never overwrite
tracked files by default."""

import json
import os
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from seawave_sim.datagen import GenerateConfig
from seawave_sim.datagen.generate import generate
from seawave_sim.datagen.replay import main as replay_main
from seawave_sim.instructions import cli as icli
from seawave_sim.instructions.llm import CallCapReached, OpenAIChat
from seawave_sim.lerobot_cli import check_command_line, policy_path_problem
from seawave_sim.video_decoder import missing_ffmpeg

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
SMALL = ["--level_sizes=[4,6,6,6]", "--train_sizes=[4,4,4,4]"]
FAIL_TORCHCODEC = """
import ctypes
real = ctypes.CDLL
def no_ffmpeg(name, *a, **k):  # what dlopen says on a machine without FFmpeg's libraries
    if "libtorchcodec" in str(name):
        raise OSError("libavutil.so.57: cannot open shared object file: No such file or directory")
    return real(name, *a, **k)
ctypes.CDLL = no_ffmpeg
"""


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("replay") / "ds"
    generate(GenerateConfig(repo_id="local/replay_test", root=str(root), num_episodes=1, skills=["pick"],
                            image_size=64, progress=False))
    return root


def free_port_url() -> str:
    with socket.socket() as s:  # bound then closed: nothing listens there
        s.bind(("127.0.0.1", 0))
        return f"http://127.0.0.1:{s.getsockname()[1]}/v1"


# -- video decoder ---------------------------------------------------------------------------

def _torchcodec_message(error: str) -> str:
    """torchcodec's own loading error, for dlopen failing with `error` on every FFmpeg version."""
    import torch
    from torchcodec import _internally_replaced_utils as u

    real = torch.ops.load_library

    def fail(path):
        raise OSError(f"Could not load this library: {path}") from OSError(error)

    torch.ops.load_library = fail
    try:
        u.load_torchcodec_shared_libraries()
    except RuntimeError as e:
        return str(e)
    finally:
        torch.ops.load_library = real
    raise AssertionError("torchcodec loaded although every load failed")


def test_missing_ffmpeg_is_recognised_and_other_causes_are_not():
    pytest.importorskip("torchcodec")
    msg = _torchcodec_message("libavutil.so.57: cannot open shared object file: No such file or directory")
    assert missing_ffmpeg(msg) and len(missing_ffmpeg(msg)) == 5  # FFmpeg 8, 7, 6, 5, 4
    other = _torchcodec_message("libtorchcodec_core5.so: undefined symbol: _ZN3c1015SmallVectorBase")
    assert missing_ffmpeg(other) is None and missing_ffmpeg("some other warning") is None


def test_reading_a_dataset_without_ffmpeg_says_one_line(dataset):
    """LeRobot's real fallback path, in a fresh process whose dlopen of torchcodec fails."""
    pytest.importorskip("torchcodec")
    code = FAIL_TORCHCODEC + f"""
import lerobot_policy_surfer  # as lerobot-train / lerobot-eval import the plugin
from lerobot.datasets.lerobot_dataset import LeRobotDataset
for _ in range(2):  # LeRobot picks a default decoder each time: still one line
    ds = LeRobotDataset("local/replay_test", root={str(dataset)!r})
ds[0]
print("backend", ds._video_backend)
"""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=False)
    assert p.returncode == 0, p.stderr[-3000:]
    assert "backend pyav" in p.stdout
    lines = [ln for ln in p.stderr.splitlines() if "torchcodec" in ln]
    assert len(lines) == 1 and "video decoder: pyav" in lines[0] and "libavutil.so" in lines[0], p.stderr
    assert "Traceback" not in p.stderr and "FFmpeg version 8" not in p.stderr


# -- seawave-replay --------------------------------------------------------------------------

def test_replay_cli_checks_exactness_and_writes_the_video(dataset, tmp_path, capsys):
    import av

    video = tmp_path / "ep0.mp4"
    assert replay_main([f"--root={dataset}", "--episode_index=0", f"--video={video}"]) == 0
    out = capsys.readouterr().out
    assert "max state error 0.00e+00" in out and ": exact" in out
    steps = int(out.split("episode 0: ")[1].split(" steps")[0])
    with av.open(str(video)) as c:
        frames = [f.to_ndarray(format="rgb24") for f in c.decode(video=0)]
    assert len(frames) == steps + 1 and frames[0].shape == (64, 64, 3)  # every observation and the outcome
    assert np.std(frames[-1]) > 5  # a rendered scene, not a blank image

    bad = tmp_path / "bad"
    shutil.copytree(dataset, bad)  # the same actions in another light: not the recorded episode
    meta = bad / "meta" / "seawave_episodes.jsonl"
    rec = json.loads(meta.read_text().splitlines()[0])
    rec["spec"]["scene"]["lighting"]["intensity"] = 0.5
    meta.write_text(json.dumps(rec) + "\n")
    assert replay_main([f"--root={bad}", "--episode_index=0"]) == 1
    assert "NOT exact" in capsys.readouterr().out


def test_replay_cli_bad_input_and_help(dataset, tmp_path, capsys):
    assert replay_main([f"--root={tmp_path}"]) == 2
    assert "not a seawave-generate dataset" in capsys.readouterr().err
    assert replay_main([f"--root={dataset}", "--episode_index=5"]) == 2
    assert "holds episodes 0..0" in capsys.readouterr().err
    p = subprocess.run([sys.executable, "-m", "seawave_sim.datagen.replay", "--help"], capture_output=True,
                       text=True, timeout=120, check=False)
    assert p.returncode == 0 and "--episode_index" in p.stdout and "--video" in p.stdout


# -- LLM backend -----------------------------------------------------------------------------

def test_no_retry_is_announced_or_waited_for_after_the_last_allowed_call(caplog):
    slept = []
    c = OpenAIChat(free_port_url(), "m", None, timeout_s=5, max_retries=3, max_calls=3, backoff_s=0.01,
                   sleep=slept.append)
    with pytest.raises(CallCapReached, match="Connection refused"):
        c.chat([{"role": "user", "content": "x"}])
    assert c.calls == 3 and slept == [0.01, 0.02]  # two waits between three calls, none after the last
    assert caplog.text.count("retrying") == 2


def test_llm_errors_are_one_line_naming_the_cause(monkeypatch, tmp_path, capsys):
    for k in ("SEAWAVE_LLM_BASE_URL", "SEAWAVE_LLM_MODEL", "SEAWAVE_LLM_API_KEY"):
        monkeypatch.delenv(k, raising=False)
    out = tmp_path / "lib.jsonl"
    assert icli.main([f"--output={out}", "--backend=llm"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "missing: base URL, model" in err and "Traceback" not in err
    assert icli.main([f"--output={out}", "--backend=llm", f"--llm_base_url={free_port_url()}", "--llm_model=m",
                      "--llm_max_calls=1", "--llm_fallback_offline=false", *SMALL]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Connection refused" in err and "nothing written" in err
    assert not out.exists()


def test_summary_counts_instructions_per_source(tmp_path, capsys):
    from test_instructions_llm import Server

    assert icli.main([f"--output={tmp_path / 'a.jsonl'}", *SMALL]) == 0
    line = capsys.readouterr().out.strip().splitlines()[-1]
    rows = [json.loads(x) for x in (tmp_path / "a.jsonl").read_text().splitlines()]
    n = {s: sum(r["source"] == s for r in rows) for s in ("grammar", "verb_noun")}
    assert f"by source: grammar {n['grammar']}, verb_noun {n['verb_noun']}" in line and "LLM" not in line
    srv = Server([(200, "Could you pick up the apple?\nPlease lift the apple off the table.")])
    try:
        assert icli.main([f"--output={tmp_path / 'b.jsonl'}", "--backend=llm", f"--llm_base_url={srv.url}",
                          "--llm_model=m", "--llm_max_calls=2", *SMALL]) == 0
    finally:
        srv.close()
    line = capsys.readouterr().out.strip().splitlines()[-1]
    assert "llm " in line and "LLM calls 2 / 2" in line and "offline grammar wrote the rest" in line


def test_instructions_help_shows_defaults(capsys):
    with pytest.raises(SystemExit) as e:
        icli.main(["--help"])
    out = capsys.readouterr().out
    assert e.value.code == 0
    for default in ("(default: instructions.jsonl)", "(default: 0)", "(default: 200)", "(default: 30.0)"):
        assert default in out


# -- --policy.path ---------------------------------------------------------------------------

def test_policy_path_problems(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    saved = tmp_path / "outputs/train/surfer_cpu/checkpoints/last/pretrained_model"
    saved.mkdir(parents=True)
    (saved / "config.json").write_text("{}")
    msg = policy_path_problem("outputs/train/surfer/checkpoints/last/pretrained_model")
    assert "no such folder" in msg and "outputs/train/surfer_cpu/checkpoints/last/pretrained_model" in msg
    assert "the saved policy is in" in policy_path_problem("outputs/train/surfer_cpu")
    assert policy_path_problem(str(saved)) is None
    assert policy_path_problem("lerobot/act_aloha") is None  # maybe a Hub repo: LeRobot's to resolve
    with pytest.raises(SystemExit):
        check_command_line(["lerobot-eval", "--policy.path", "no/such/deep/folder"])
    check_command_line(["pytest", "--policy.path=no/such/deep/folder"])  # only LeRobot's programs


def test_lerobot_eval_of_a_hand_camera_checkpoint_needs_the_hand_camera(tmp_path):
    ckpt = tmp_path / "pretrained_model"
    ckpt.mkdir()
    feats = {"observation.images.front": {}, "observation.images.wrist": {}, "observation.state": {}}
    (ckpt / "config.json").write_text(json.dumps({"type": "surfer", "input_features": feats}))
    argv = ["lerobot-eval", f"--policy.path={ckpt}", "--env.type=seawave", "--env.task=level_1"]
    p = subprocess.run([str(BIN / "lerobot-eval"), *argv[1:]], capture_output=True, text=True, timeout=300,
                       check=False)
    assert p.returncode == 2
    assert "--env.wrist_camera=true" in p.stderr and "Traceback" not in p.stderr
    check_command_line(argv + ["--env.wrist_camera=true"])  # asked for: fine
    front_only = dict(feats)
    del front_only["observation.images.wrist"]
    (ckpt / "config.json").write_text(json.dumps({"type": "surfer", "input_features": front_only}))
    check_command_line(argv)  # a front-camera checkpoint needs nothing
    with pytest.raises(SystemExit):  # ... but the front camera
        check_command_line(argv + ["--env.front_camera=false"])
    hand_only = {"observation.images.wrist": {}, "observation.state": {}}
    (ckpt / "config.json").write_text(json.dumps({"type": "surfer", "input_features": hand_only}))
    check_command_line(argv + ["--env.wrist_camera=true", "--env.front_camera=false"])


def test_lerobot_eval_names_a_missing_checkpoint_folder(tmp_path):
    p = subprocess.run([str(BIN / "lerobot-eval"), "--policy.path=outputs/train/surfer/checkpoints/last/pretrained_model",
                        "--env.type=seawave", "--env.task=level_1"], cwd=tmp_path, capture_output=True, text=True,
                       timeout=300, check=False)
    assert p.returncode == 2
    assert "no such folder" in p.stderr and "HFValidationError" not in p.stderr and "Traceback" not in p.stderr


# -- outputs ---------------------------------------------------------------------------------

def test_tools_write_under_outputs_by_default():
    import draccus

    from seawave_sim.contact_sheet import ContactSheetConfig

    assert draccus.parse(ContactSheetConfig, args=[]).output.startswith("outputs/")
    p = subprocess.run([sys.executable, str(REPO / "benchmarks/bench_env.py"), "--help"], capture_output=True,
                       text=True, timeout=120, check=False)
    assert p.returncode == 0 and "default: outputs/bench_env.json" in p.stdout
    tracked = subprocess.run(["git", "ls-files", "MUJOCO_LOG.TXT"], cwd=REPO, capture_output=True, text=True,
                             check=False)
    assert tracked.returncode != 0 or not tracked.stdout.strip()  # MuJoCo's log is not a tracked file


@pytest.mark.parametrize("error, says, not_says", [
    (OSError(28, "No space left on device"), "write error: OSError", "fix the cause"),
    (ConnectionError("Could not connect to the Ray cluster at 127.0.0.1:6379"), "error: ConnectionError", "free space"),
])
def test_generate_names_a_full_disk_and_nothing_else_as_one(error, says, not_says, tmp_path, monkeypatch, capsys):
    import seawave_sim.datagen.generate as gen
    from seawave_sim.datagen import cli

    def fail(cfg):
        raise error

    monkeypatch.setattr(gen, "generate", fail)
    code = cli.main([f"--root={tmp_path / 'ds'}", "--repo_id=local/x", "--num_episodes=1", "--levels=[1]"])
    err = capsys.readouterr().err
    assert code == 1 and says in err and not_says not in err and "resume" in err


def test_bench_policy_refuses_an_override_the_policy_lacks_before_building_anything():
    p = subprocess.run([sys.executable, str(REPO / "benchmarks/bench_policy.py"), "--presets", "surfer_cpu",
                        "--set", "cnn_stride=[2,2,2,1]"], capture_output=True, text=True, timeout=300, check=False)
    assert p.returncode != 0
    assert "cnn_stride=[2,2,2,1]" in p.stderr and "cnn_strides" in p.stderr and "dim_model" in p.stderr
    assert "select_action" not in p.stdout  # refused before the first preset was timed


def test_bench_policy_overrides_are_decoded_as_lerobot_train_decodes_them():
    sys.path.insert(0, str(REPO / "benchmarks"))
    try:
        import bench_policy
    finally:
        sys.path.pop(0)
    overrides = bench_policy.parse_overrides(["cnn_strides=[2,2,2,1]", "dim_model=256", "fusion=concat",
                                              "use_scene_prediction=false", 'cameras=["wrist"]'])
    assert overrides == {"cnn_strides": (2, 2, 2, 1), "dim_model": 256, "fusion": "concat",
                         "use_scene_prediction": False, "cameras": ["wrist"]}
    _, cfg = bench_policy.surfer_from_preset("surfer_cpu.json", None, {k: overrides[k] for k in list(overrides)[:4]})
    assert cfg.cnn_strides == (2, 2, 2, 1) and cfg.dim_model == 256 and cfg.fusion == "concat"
    assert not cfg.use_scene_prediction
    with pytest.raises(SystemExit, match="dim_model=abc"):
        bench_policy.parse_overrides(["dim_model=abc"])


@pytest.mark.parametrize("argv", [
    ["-c", "import sys; from seawave_sim.benchmark.entry import main; rc = main(['--help']); "
           "assert rc == 0 and 'torch' not in sys.modules, sorted(m for m in sys.modules if 'torch' in m)[:3]"],
    ["-c", "import runpy, sys; sys.argv = ['diagnose_policy.py', '--help']\n"
           "try:\n    runpy.run_path('scripts/diagnose_policy.py', run_name='__main__')\n"
           "except SystemExit as e:\n    assert e.code == 0 and 'torch' not in sys.modules"],
])
def test_help_answers_before_torch_loads(argv):
    """`--help` of the commands whose work needs torch and LeRobot (8-18 s to import here)."""
    p = subprocess.run([sys.executable, *argv], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "--protocol_seed" in p.stdout or "Why a trained checkpoint fails" in p.stdout


@pytest.mark.parametrize("args, says", [
    (["gripper", "ckpt", "grasp", "12", "96"], "SKILL is one of pick, place, move_near"),
    (["stages", "ckpt", "pick", "twelve", "96"], "N is a whole number, got 'twelve'"),
    (["fit", "ckpt", "root", "0"], "fit CKPT DATASET_ROOT FIRST_EPISODE N_EPISODES; got 3 argument(s)"),
    (["bogus"], "the first argument is one of consistency, reach, stages"),
])
def test_diagnose_policy_refuses_a_bad_command_line_before_torch_loads(args, says):
    code = ("import runpy, sys; sys.argv = ['diagnose_policy.py', *sys.argv[1:]]\n"
            "try:\n    runpy.run_path('scripts/diagnose_policy.py', run_name='__main__')\n"
            "except SystemExit as e:\n    assert 'torch' not in sys.modules; raise")
    p = subprocess.run([sys.executable, "-c", code, *args], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert p.returncode == 1 and says in p.stderr, p.stderr[-2000:]


@pytest.mark.parametrize("flags, says", [(["--by_step"], "--by_step goes with --around_grasp"),
                                         (["--grads=2", "--around_grasp"], "choose one of --grads=N and --around_grasp")])
def test_loss_by_skill_refuses_flags_that_do_not_go_together(flags, says):
    p = subprocess.run([sys.executable, str(REPO / "scripts/loss_by_skill.py"), "root", "ckpt", *flags],
                       capture_output=True, text=True, timeout=120, check=False)
    assert p.returncode == 2 and says in p.stderr, p.stderr[-2000:]


def test_bench_cnn_refuses_bad_widths_and_prices_each_width_it_is_given():
    script = str(REPO / "benchmarks/bench_cnn.py")
    bad = subprocess.run([sys.executable, script, "--channels", "16,x"], capture_output=True, text=True,
                         timeout=120, check=False)
    assert bad.returncode == 2 and "comma-separated channel widths" in bad.stderr and "| cnn_channels" not in bad.stdout
    ok = subprocess.run([sys.executable, script, "--channels", "8,16", "4,8", "--batch", "2", "--image_size", "16",
                         "--rounds", "1", "--calls", "1"], capture_output=True, text=True, timeout=120, check=False,
                        env={**os.environ, "OMP_NUM_THREADS": "1"})
    assert ok.returncode == 0, ok.stderr
    rows = [line for line in ok.stdout.splitlines() if line.startswith("| [")]
    assert [r.split(" | ")[0] for r in rows] == ["| [8, 16]", "| [4, 8]"] and rows[0].endswith("| 1.00 |")
