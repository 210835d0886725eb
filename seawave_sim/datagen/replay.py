"""`seawave-replay`: rebuild an episode's scene from its stored spec and replay its recorded actions.

    seawave-replay --root=/tmp/seawave_demo --episode_index=0 --video=outputs/replay_0.mp4

Physics is deterministic for a given MuJoCo build, so the replayed states match the recorded
`observation.state` and the episode ends in the same outcome (a kept episode is a success). The
command checks both, compares the replayed camera frames with the dataset's decoded video (lossy:
a small mean difference is expected, a different scene is not) and exits 1 when the replay is not
exact. `--video` writes the replayed frames as an MP4 (LeRobot's encoder).
"""

from __future__ import annotations

import os
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from seawave_sim.datagen.expert_noise import executed_actions
from seawave_sim.datagen.shards import EPISODES_FILE, read_jsonl

IMAGE_KEY = "observation.images.front"


@dataclass
class ReplayResult:
    episode_index: int
    success: bool  # the skill's predicate after the last replayed action
    steps: int
    max_state_error: float  # max |replayed - recorded observation.state| over the episode
    image_error: float | None = None  # mean |replayed render - decoded video frame| in 0..255
    frames: list = field(default_factory=list, repr=False)  # replayed front images (keep_frames)

    def exact(self, tolerance: float = 1e-5, image_tolerance: float = 8.0) -> bool:
        images_ok = self.image_error is None or self.image_error <= image_tolerance
        return self.success and self.max_state_error <= tolerance and images_ok


def episode_records(root: str | Path) -> list[dict]:
    return read_jsonl(Path(root) / "meta" / EPISODES_FILE)


def replay_episode(root: str | Path, episode_index: int, repo_id: str | None = None,
                   compare_images: bool = False, keep_frames: bool = False) -> ReplayResult:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from seawave_sim.env import SeaWaveEnv
    from seawave_sim.scene import EpisodeSpec

    root = Path(root)
    records = episode_records(root)
    if not 0 <= episode_index < len(records):
        raise ValueError(f"episode {episode_index} is not in {root} (it holds episodes 0..{len(records) - 1})")
    rec = records[episode_index]
    assert rec["episode_index"] == episode_index
    ds = LeRobotDataset(repo_id or "local/replay", root=root, episodes=[episode_index])
    frames = ds.hf_dataset.with_format("numpy")
    keep = np.asarray(frames["episode_index"]) == episode_index  # Column objects do not broadcast
    # the actions the env was stepped with: the recorded ones plus the expert's pushes, if any
    actions = executed_actions(rec, np.asarray(frames["action"])[keep])
    states = np.asarray(frames["observation.state"])[keep]
    recorded = _decoded_frames(ds, episode_index) if compare_images else None
    spec = EpisodeSpec.from_dict(rec["spec"])
    env = SeaWaveEnv(level=spec.level, skills=[spec.skill], image_size=spec.scene.camera.width,
                     episode_length=len(actions), variant=spec.variant)
    try:
        obs, info = env.reset(options={"episode_spec": spec})
        err, img_err, shown = 0.0, [], []
        for k, (state, action) in enumerate(zip(states, actions)):
            err = max(err, float(np.abs(obs["agent_pos"] - state).max()))
            image = obs["pixels"]["front"]
            if recorded is not None:
                img_err.append(float(np.abs(image.astype(np.float32) - recorded[k]).mean()))
            if keep_frames:
                shown.append(image)
            obs, _, _, _, info = env.step(action)
        if keep_frames:
            shown.append(obs["pixels"]["front"])  # the outcome, after the last action
        return ReplayResult(episode_index, bool(info["is_success"]), len(actions), err,
                            float(np.mean(img_err)) if img_err else None, shown)
    finally:
        env.close()


def _decoded_frames(ds, episode_index: int) -> np.ndarray:
    """The episode's recorded camera frames, HxWx3 in 0..255, as the dataset decodes them."""
    lo = ds.meta.episodes[episode_index]["dataset_from_index"]
    hi = ds.meta.episodes[episode_index]["dataset_to_index"]
    out = []
    for i in range(hi - lo):
        chw = ds[i][IMAGE_KEY]  # float 0..1, CxHxW (the dataset holds this one episode)
        out.append(np.rint(chw.numpy().transpose(1, 2, 0) * 255.0))
    return np.stack(out).astype(np.float32)


def write_video(frames: list[np.ndarray], path: str | Path, fps: int = 10) -> Path:
    import av
    from lerobot.configs.video import RGBEncoderConfig
    from lerobot.datasets.video_utils import encode_video_frames
    from PIL import Image

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="seawave_replay_") as tmp:
        for k, f in enumerate(frames):
            Image.fromarray(f).save(Path(tmp) / f"frame-{k:06d}.png")
        # h264 plays anywhere; x264 prints its statistics when the encoder is freed, after
        # LeRobot has restored libav's default logger: silence that logger itself
        av.logging.set_libav_level(av.logging.ERROR)
        encode_video_frames(tmp, path, fps, RGBEncoderConfig(vcodec="h264"), log_level=None, overwrite=True)
    return path


@dataclass
class ReplayConfig:
    """Replay one episode of a seawave-generate dataset and check that it is exact."""

    root: str = ""  # the seawave-generate dataset folder (its --root)
    episode_index: int = 0  # which episode (0-based, as in meta/seawave_episodes.jsonl)
    repo_id: str | None = None  # only names the dataset while reading it
    video: str | None = None  # write the replayed front camera frames to this MP4
    tolerance: float = 1e-5  # largest allowed |replayed - recorded| state difference
    image_tolerance: float = 8.0  # largest allowed mean pixel difference to the (lossy) video
    compare_images: bool = True  # decode the recorded video and compare it with the replayed frames


def main(argv: list[str] | None = None) -> int:
    import draccus

    argv = sys.argv[1:] if argv is None else argv
    try:
        cfg = draccus.parse(config_class=ReplayConfig, args=argv, prog="seawave-replay")
    except SystemExit as e:  # draccus printed the help or the parse error
        return 0 if e.code in (0, None) else 2
    root = Path(cfg.root).expanduser()
    if not cfg.root or not (root / "meta" / EPISODES_FILE).is_file():
        print(f"seawave-replay: error: --root={cfg.root!r} is not a seawave-generate dataset "
              f"(no meta/{EPISODES_FILE})", file=sys.stderr)
        return 2
    from seawave_sim.video_decoder import announce

    announce("seawave-replay")
    try:
        r = replay_episode(root, cfg.episode_index, cfg.repo_id, compare_images=cfg.compare_images,
                           keep_frames=bool(cfg.video))
    except ValueError as e:
        print(f"seawave-replay: error: {e}", file=sys.stderr)
        return 2
    images = "" if r.image_error is None else f", mean pixel difference to the video {r.image_error:.2f}/255"
    ok = r.exact(cfg.tolerance, cfg.image_tolerance)
    print(f"episode {r.episode_index}: {r.steps} steps replayed, success {r.success}, "
          f"max state error {r.max_state_error:.2e}{images}: {'exact' if ok else 'NOT exact'}")
    if cfg.video:
        print(f"wrote {write_video(r.frames, cfg.video)}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
