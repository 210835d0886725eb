"""The hand (wrist) camera: it looks down past the fingers at the workspace, is recorded by
seawave-generate as observation.images.wrist, and seawave-benchmark renders it for the checkpoints
that read it."""

import json

import numpy as np
import pytest

from seawave_sim.benchmark import policies as pol
from seawave_sim.benchmark.cli import BenchmarkConfig, prepare
from seawave_sim.scene import SpecError
from seawave_sim.segmentation import body_of_pixels, centroid, render_segmentation
from seawave_sim.tables import WORKSPACE_X, WORKSPACE_Y
from helpers import sim_with

SIZE = 96


def _wrist_view(objects):
    sim = sim_with(objects)
    try:
        bodies = body_of_pixels(sim.model, render_segmentation(sim.model, sim.data, SIZE, camera="wrist"))
        fingers = [sim.model.body(n).id for n in ("panda_leftfinger", "panda_rightfinger")]
        return bodies, sim.body_ids[0], fingers, sim.data.site("tcp").xpos.copy()
    finally:
        sim.close()


@pytest.mark.parametrize("x, y", [(WORKSPACE_X[0], WORKSPACE_Y[0]), (WORKSPACE_X[0], WORKSPACE_Y[1]),
                                  (WORKSPACE_X[1], WORKSPACE_Y[0]), (WORKSPACE_X[1], WORKSPACE_Y[1])])
def test_every_workspace_corner_is_in_view_from_the_ready_pose(x, y):
    bodies, obj, fingers, _ = _wrist_view([("Apple", x, y, 0.0)])
    assert (bodies == obj).sum() >= 20, "an apple at a workspace corner must show at 96 px"
    border = np.zeros((SIZE, SIZE), bool)
    border[[0, -1], :] = border[:, [0, -1]] = True
    assert not (bodies == obj)[border].any(), "cut by the image border"
    for f in fingers:  # the fingertips are in view: grasp alignment can be seen
        assert (bodies == f).sum() > 50


def test_object_under_the_tcp_is_centred_left_is_left_and_farther_is_higher():
    """The front camera's conventions: robot left shows left, away from the robot shows up."""
    _, _, fingers, tcp = _wrist_view([("Apple", 0.5, 0.0, 0.0)])
    below, obj, _, _ = _wrist_view([("Apple", tcp[0], tcp[1], 0.0)])
    cu, cv = centroid(below == obj)
    assert abs(cu - SIZE / 2) < 0.1 * SIZE and abs(cv - SIZE / 2) < 0.15 * SIZE, (cu, cv)
    views = {(x, y): _wrist_view([("Apple", x, y, 0.0)]) for x, y in [(0.5, 0.15), (0.5, -0.15), (0.62, 0.0)]}
    (left, o1, _, _), (right, o2, _, _), (far, o3, _, _) = views.values()
    assert centroid(left == o1)[0] < SIZE / 2 < centroid(right == o2)[0]
    assert centroid(far == o3)[1] < cv
    for f in fingers:  # the fingertips are at the bottom of the image, as seen from behind the hand
        assert centroid(below == f)[1] > 0.6 * SIZE


def test_generated_dataset_records_both_cameras(tmp_path):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from seawave_sim.datagen.config import GenerateConfig
    from seawave_sim.datagen.generate import generate

    cfg = GenerateConfig(repo_id="local/wrist", root=str(tmp_path / "ds"), num_episodes=1, skills=["pick"],
                         image_size=32, wrist_camera=True, progress=False).validate()
    generate(cfg)
    ds = LeRobotDataset("local/wrist", root=tmp_path / "ds")
    assert {"observation.images.front", "observation.images.wrist"} <= set(ds.meta.features)
    frame = ds[0]
    front, wrist = frame["observation.images.front"], frame["observation.images.wrist"]
    assert front.shape == wrist.shape == (3, 32, 32)
    assert (front - wrist).abs().mean() > 0.05, "two different views, not one camera twice"
    identity = json.loads((tmp_path / "ds" / "meta" / "seawave_generation.json").read_text())["identity"]
    assert identity["wrist_camera"] is True  # a resume with the other setting is refused


def _checkpoint(tmp_path, cameras):
    folder = tmp_path / ("ckpt_" + "_".join(cameras))
    folder.mkdir()
    feats = {f"observation.images.{c}": {"type": "VISUAL", "shape": [3, 32, 32]} for c in cameras}
    feats["observation.state"] = {"type": "STATE", "shape": [7]}
    (folder / "config.json").write_text(json.dumps({"type": "surfer", "input_features": feats}))
    return str(folder)


def test_benchmark_turns_the_wrist_camera_on_for_checkpoints_that_read_it(tmp_path):
    wrist, front = _checkpoint(tmp_path, ["front", "wrist"]), _checkpoint(tmp_path, ["front"])
    assert pol.camera_inputs(wrist) == ["front", "wrist"] and pol.camera_inputs("blind") == []
    common = dict(tasks=["level_1"], skills=["pick"], n_episodes=1, image_size=32)
    cfg = BenchmarkConfig(policies=[front, wrist], **common)
    prepare(cfg)
    assert cfg.wrist_camera is True
    cfg = BenchmarkConfig(policies=[front], **common)
    prepare(cfg)
    assert cfg.wrist_camera is False and cfg.front_camera is True
    hand = _checkpoint(tmp_path, ["wrist"])  # reads only the hand camera: the front one is not rendered
    cfg = BenchmarkConfig(policies=[hand, "expert"], **common)
    prepare(cfg)
    assert (cfg.front_camera, cfg.wrist_camera) == (False, True)
    cfg = BenchmarkConfig(policies=["expert", "random"], **common)  # the built-ins look at nothing
    prepare(cfg)
    assert (cfg.front_camera, cfg.wrist_camera) == (False, False)
    with pytest.raises(SpecError, match="front_camera=false"):
        prepare(BenchmarkConfig(policies=[front], front_camera=False, **common))
    with pytest.raises(SpecError, match="wrist_camera=false"):
        prepare(BenchmarkConfig(policies=[wrist], wrist_camera=False, **common))
    with pytest.raises(SpecError, match="front and wrist"):
        prepare(BenchmarkConfig(policies=[_checkpoint(tmp_path, ["side"])], **common))


def test_cameras_not_asked_for_are_not_rendered_and_never_change_the_episode():
    """Front + hand, hand only, and none: the same episode under the same actions gives the same
    physics state and the same hand-camera pixels; a camera left out is absent from observations
    (and from the observation space), and render() still shows the front view."""
    from seawave_sim.env import SeaWaveEnv

    envs = [SeaWaveEnv(level=1, image_size=32, skills=["pick"], wrist_camera=w, front_camera=f)
            for f, w in ((True, True), (False, True), (False, False))]
    actions = np.random.default_rng(0).uniform(-1, 1, (6, 7)).astype(np.float32)
    traces = []
    for env in envs:
        obs, _ = env.reset(seed=3)
        trace = [(obs["agent_pos"].copy(), {k: v.copy() for k, v in obs["pixels"].items()})]
        for a in actions:
            obs = env.step(a)[0]
            trace.append((obs["agent_pos"].copy(), {k: v.copy() for k, v in obs["pixels"].items()}))
        traces.append((trace, env.sim.data.qpos.copy()))
    assert list(envs[0].observation_space["pixels"].spaces) == ["front", "wrist"]
    assert list(envs[1].observation_space["pixels"].spaces) == ["wrist"]
    assert list(envs[2].observation_space["pixels"].spaces) == []
    (both, q_both), (hand, q_hand), (none, q_none) = traces
    np.testing.assert_array_equal(q_both, q_hand)
    np.testing.assert_array_equal(q_both, q_none)
    for (s0, p0), (s1, p1), (s2, p2) in zip(both, hand, none):
        np.testing.assert_array_equal(s0, s1)
        np.testing.assert_array_equal(s0, s2)
        assert set(p1) == {"wrist"} and p2 == {}
        np.testing.assert_array_equal(p0["wrist"], p1["wrist"])
    np.testing.assert_array_equal(envs[1].render(), both[-1][1]["front"])
    np.testing.assert_array_equal(envs[0].render(), both[-1][1]["front"])
    for env in envs:
        env.close()
