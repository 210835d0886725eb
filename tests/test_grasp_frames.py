"""scripts/grasp_frames.py: which frames of a demonstration are compared around its grasp."""

import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "scripts"))

import grasp_frames  # noqa: E402


def test_the_twin_of_the_frame_after_the_close_is_on_the_way_down_at_the_same_height():
    # place-shaped: approach down to 0.10, close sent at frame 3, up to 0.18, back down, open sent at 14
    z = np.array([0.20, 0.15, 0.11, 0.10, 0.10, 0.12, 0.14, 0.16, 0.18, 0.16, 0.14, 0.12, 0.105, 0.10, 0.10, 0.15])
    grip = np.r_[np.ones(3), np.zeros(11), np.ones(2)]
    assert grasp_frames.grasp_frames(z, grip) == (3, 14)  # the twin: the last low frame, where it opens
    # pick-shaped: the hand waits low a few steps, goes up and stays: no way down, no twin
    pick = np.array([0.20, 0.15, 0.11, 0.10, 0.10, 0.10, 0.10, 0.10, 0.13, 0.16, 0.18, 0.18, 0.18, 0.18, 0.18, 0.18])
    assert grasp_frames.grasp_frames(pick, grip) == (3, None)
    assert grasp_frames.grasp_frames(z, np.ones(len(z))) is None  # never closes


def test_differences_are_mean_absolute_pixel_changes_of_255():
    frames = {i: np.zeros((4, 4, 3)) for i in range(6)}
    frames[3] = np.full((4, 4, 3), 0.5)  # the fingers close between frames 2 and 3
    frames[5] = np.full((4, 4, 3), 0.5)  # the way down looks like the frame after the close
    out = grasp_frames.differences(frames.__getitem__, 2, 5)
    assert out == {"close": 127.5, "next": 127.5, "way_down": 0.0}
    assert "way_down" not in grasp_frames.differences(frames.__getitem__, 2, None)


def test_bad_skills_are_refused_with_the_choices_before_any_dataset_is_read(tmp_path):
    p = subprocess.run([sys.executable, str(REPO / "scripts/grasp_frames.py"), str(tmp_path), "--skills=plce"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and "plce" in p.stderr and "move_near" in p.stderr
