"""Closed loop: where a checkpoint's target head puts the target, against where it is, step by step.

    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/diagnose_servo.py CKPT SKILL N [--steps=40] [--image_size=96]

The checkpoint drives the first N level-1 protocol episodes of SKILL. At every step its target head
(trained with --policy.target_loss_weight) estimates the target's offset from the hand on the frame
the policy acts on; the physics state gives the true offset. Printed per episode every third step:
"true x-y distance / head's x-y error" (cm); then, binned by the true distance, the head's median x-y
and z errors and the median x-y size of the executed action. A head whose error equals the true
distance believes the hand is already over the object (EXPERIMENTS series E: where the policy stalls).
"""

from __future__ import annotations

import sys

USAGE = __doc__
if __name__ == "__main__" and (len(sys.argv) < 4 or "--help" in sys.argv or "-h" in sys.argv):
    print(USAGE)
    sys.exit(0 if "--help" in sys.argv or "-h" in sys.argv else 2)

import numpy as np  # noqa: E402
import torch  # noqa: E402

BINS = ((0, 3), (3, 6), (6, 10), (10, 20), (20, 100))  # cm of true x-y distance


def servo(ckpt: str, skill: str, n: int, steps: int = 40, size: int = 96) -> np.ndarray:
    """Rows (true x-y cm, head x-y error cm, head z error cm, |action x-y| cm), one per step."""
    from lerobot.utils.constants import OBS_LANGUAGE_ATTENTION_MASK, OBS_LANGUAGE_TOKENS, OBS_STATE

    import diagnose_policy as dp
    from seawave_sim.datagen.env_state import frame_env_state

    specs = [s for s in dp.protocol_episodes("level_1", 95, image_size=size) if s.skill == skill][:n]
    wrist = dp.reads_wrist(ckpt)
    lp = dp.pol.load_policy(ckpt, dp.SeaWaveEnvConfig(task="level_1", image_size=size, wrist_camera=wrist), None)
    policy, model = lp.policy, lp.policy.model
    if not hasattr(model, "target_head"):
        raise SystemExit(f"{ckpt} was trained without --policy.target_loss_weight: it has no target head")
    pre, post, env_pre = (lp.processors[k] for k in ("preprocessor", "postprocessor", "env_preprocessor"))
    rows = []
    for spec in specs:
        env = dp.SeaWaveEnv(level=1, skills=[skill], image_size=size, wrist_camera=wrist, variant=spec.variant)
        obs, _ = env.reset(options={"episode_spec": spec})
        policy.reset()
        line = []
        for t in range(steps):
            o = dp.observation_batch(obs)
            o["task"] = [env.task]
            b = pre(env_pre(o))
            with torch.inference_mode():
                text = model.encode_instruction(b[OBS_LANGUAGE_TOKENS], b[OBS_LANGUAGE_ATTENTION_MASK])
                frames = model.tokenize_frames([b[k] for k in policy.image_keys], text).unsqueeze(1)
                _, pooled = model.predict_action(frames, b[OBS_STATE].unsqueeze(1), text, return_pooled=True)
                guess = model.target_estimate(frames, pooled)[0].numpy() / 10.0  # decimetres -> m
                action = post(policy.select_action(b)).squeeze(0).numpy()
            true = frame_env_state(env.sim, spec.skill, env.target_index, env.reference_index)
            row = (100 * np.linalg.norm(true[:2]), 100 * np.linalg.norm(guess[:2] - true[:2]),
                   100 * abs(guess[2] - true[2]), 100 * np.linalg.norm(action[:2]))
            rows.append(row)
            if t % 3 == 0:
                line.append(f"{row[0]:.0f}/{row[1]:.0f}")
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                break
        env.close()
        print(f"   {spec.target:<14}" + " ".join(line), flush=True)
    return np.array(rows)


def summary(rows: np.ndarray) -> list[str]:
    out = []
    for lo, hi in BINS:
        m = (rows[:, 0] >= lo) & (rows[:, 0] < hi)
        if m.any():
            out.append(f"true x-y {lo}-{hi} cm: {m.sum()} steps, head x-y error {np.median(rows[m, 1]):.1f} cm, "
                       f"z error {np.median(rows[m, 2]):.1f} cm, |action x-y| {np.median(rows[m, 3]):.1f} cm (medians)")
    return out


if __name__ == "__main__":
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent))
    pos = [a for a in sys.argv[1:] if not a.startswith("--")]
    opts = dict(a[2:].split("=", 1) for a in sys.argv[1:] if a.startswith("--"))
    ckpt, skill, n = pos[0], pos[1], int(pos[2])
    sys.argv = sys.argv[:1]  # diagnose_policy parses nothing at import, but keep argv clean
    print(f"{ckpt} {skill}: per episode every 3rd step, true x-y distance / head x-y error (cm)")
    print("\n".join(summary(servo(ckpt, skill, n, int(opts.get("steps", 40)), int(opts.get("image_size", 96))))))
