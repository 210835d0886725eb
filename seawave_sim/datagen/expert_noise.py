"""Pushes added to the expert's executed actions (DART-style disturbance injection).

Why: a clean expert's demonstrations only visit states on its own path. The policy's first
mistake (a hand 4 cm beside the object, 10 cm too high) leads to states it never saw, and the
close is then timed by the arm's state instead of by what the camera shows (EXPERIMENTS series J,
Z). With pushes, the hand is knocked off the path for a few steps, the expert corrects from where
the hand really is, and the dataset records the expert's *clean* action in those off-path states:
recoveries, labelled.

The executed action is the recorded action plus a push. The pushes are a function of the
episode's seed alone (never of the physics), so a replay rebuilds them from the episode record and
stays exact. Only the position is pushed: the orientation and the gripper command are the
expert's own.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

NOISE_TAG = 0xDA27  # keeps the pushes' random stream apart from the scene's and the planner's
START_PROB = 0.1  # per control step without a push: the chance that one starts
PUSH_STEPS = 3  # control steps a push lasts (0.3 s at 10 Hz)


@dataclass(frozen=True)
class ExpertNoise:
    scale: float = 0.0  # m per control step of a push (0: the clean expert)

    @property
    def enabled(self) -> bool:
        return self.scale > 0

    def pushes(self, seed: int, steps: int) -> np.ndarray:
        """(steps, 7) float32 pushes for an episode with this scene seed. Every step draws the
        same count of numbers, so a shorter episode's pushes are a prefix of a longer one's."""
        out = np.zeros((steps, 7), dtype=np.float32)
        if not self.enabled:
            return out
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), NOISE_TAG]))
        left, push = 0, np.zeros(3)
        for t in range(steps):
            start, direction = rng.random(), rng.normal(size=3)
            if left == 0 and start < START_PROB:
                left, push = PUSH_STEPS, self.scale * direction / max(np.linalg.norm(direction), 1e-9)
            if left:
                out[t, :3] = push
                left -= 1
        return out

    def to_record(self) -> dict:
        return {"scale": self.scale, "start_prob": START_PROB, "push_steps": PUSH_STEPS}


def from_record(record: dict) -> ExpertNoise:
    """The noise an episode was generated with (none for episodes recorded before it existed)."""
    rec = record.get("expert_noise") or {}
    if rec and (rec.get("start_prob") != START_PROB or rec.get("push_steps") != PUSH_STEPS):
        raise ValueError(f"episode {record.get('episode_index')} was pushed with {rec}, which this version of "
                         f"seawave_sim cannot rebuild (it pushes with start_prob={START_PROB}, push_steps={PUSH_STEPS})")
    return ExpertNoise(float(rec.get("scale", 0.0)))


def executed_actions(record: dict, actions: np.ndarray) -> np.ndarray:
    """The actions the environment was stepped with when this episode was recorded."""
    actions = np.asarray(actions, dtype=np.float32)
    noise = from_record(record)
    return actions + noise.pushes(record["seed"], len(actions)) if noise.enabled else actions
