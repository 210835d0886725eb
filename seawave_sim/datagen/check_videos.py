"""Does every video of a LeRobot dataset hold one frame per recorded step?

    python -m seawave_sim.datagen.check_videos --root=<dataset>

LeRobot's streaming encoder drops a frame, with only a warning, when its queue stays full for
0.1 s. The video's later frames then each show the step after the one they are read for, and the
file's last step has no frame. seawave-generate now prevents this and checks every shard
(`shards.check_video_frames`); this command checks a dataset made before that, or by anyone
else. It reads the frame counts from the mp4 headers (no decoding: seconds for thousands of
episodes) and compares them with meta/episodes. It prints each bad file with the episodes it
holds, which are the ones to delete (`lerobot-edit-dataset --operation.type=delete_episodes`).
Exit status 1 if any file is short or long.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path


@dataclass
class VideoFault:
    camera: str
    path: Path
    frames: int  # in the video
    steps: int  # recorded for it in meta/episodes
    episodes: tuple[int, int]  # first and last episode it holds

    def describe(self) -> str:
        return (f"{self.camera}: {self.path.name} holds {self.frames} frames for {self.steps} recorded steps "
                f"(episodes {self.episodes[0]}-{self.episodes[1]})")


def video_faults(root: Path) -> list[VideoFault]:
    import av
    import pandas as pd

    root = Path(root)
    parts = sorted((root / "meta" / "episodes").glob("chunk-*/file-*.parquet"))
    if not parts:
        raise FileNotFoundError(f"{root} is not a LeRobot v3 dataset: no meta/episodes/chunk-*/file-*.parquet")
    eps = pd.concat([pd.read_parquet(p) for p in parts])
    # the features, not meta/episodes' columns: LeRobot's remove_feature leaves the removed camera's columns
    features = json.loads((root / "meta" / "info.json").read_text())["features"]
    cameras = sorted(k for k, f in features.items() if f.get("dtype") == "video")
    faults = []
    for cam in cameras:
        for (chunk, file), g in eps.groupby([f"videos/{cam}/chunk_index", f"videos/{cam}/file_index"]):
            path = root / "videos" / cam / f"chunk-{int(chunk):03d}" / f"file-{int(file):03d}.mp4"
            with av.open(str(path)) as c:
                frames = int(c.streams.video[0].frames)
            steps = int(g["length"].sum())
            if frames != steps:
                faults.append(VideoFault(cam, path, frames, steps,
                                         (int(g["episode_index"].min()), int(g["episode_index"].max()))))
    return faults


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", required=True, help="the dataset's folder")
    args = ap.parse_args(argv)
    try:
        faults = video_faults(Path(args.root))
    except FileNotFoundError as e:
        print(f"check_videos: {e}", file=sys.stderr)
        return 2
    for f in faults:
        print(f.describe())
    if not faults:
        print(f"{args.root}: every video holds one frame per recorded step")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main())
