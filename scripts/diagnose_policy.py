"""Why a trained checkpoint fails, measured (docs/EXPERIMENTS.md, series B, D, I and J).

    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/diagnose_policy.py consistency CKPT DATASET_ROOT EPISODE
    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/diagnose_policy.py reach CKPT SKILL N IMAGE_SIZE [--trace]
    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/diagnose_policy.py stages CKPT SKILL N IMAGE_SIZE [PROTOCOL_SEED]
    OMP_NUM_THREADS=1 python scripts/diagnose_policy.py fit CKPT DATASET_ROOT FIRST_EPISODE N_EPISODES
    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/diagnose_policy.py direction CKPT N IMAGE_SIZE
    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/diagnose_policy.py roles CKPT N IMAGE_SIZE
    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/diagnose_policy.py gripper CKPT SKILL N IMAGE_SIZE
    OMP_NUM_THREADS=1 python scripts/diagnose_policy.py grads CKPT DATASET_ROOT
    MUJOCO_GL=egl OMP_NUM_THREADS=1 python scripts/diagnose_policy.py where CKPT SKILL N IMAGE_SIZE [DATASET_ROOT] [--level=L]

`consistency`: one dataset episode through the training path (LeRobotDataset frames, the policy's
preprocessor) and through the evaluation path (the env rendering the episode's stored spec,
LeRobot's preprocess_observation, env and policy preprocessors, stepping the recorded actions):
the actions must agree (else train and eval disagree), and their error against the expert's
actions says how well the demonstrations are fitted.
`reach`: the first N level-1 protocol episodes of SKILL, expert and checkpoint: how near the
fingers come to the target (x-y, and height above it there) and whether the gripper closes.
`stages`: the first N level-1 protocol episodes of SKILL (a grasping skill: pick, place, move_near),
expert and checkpoint: how far each episode gets through grasp -> lift -> set down -> release, from
physics state every control step (both fingers on the target, its lowest point above the table,
contact with the gripper, and for move_near the gap to the reference object and whether the
reference, the other object named, was grasped or moved instead), so a 0 % skill says which stage
it stops at; and how far the hand rises in the 5 steps after the grasp (a hand that hovers there
answers the way up and the way down with their mean: series AC).
`fit`: the checkpoint's predicted action chunks against the demonstrations' on N episodes of a
dataset (training data, or a held-out dataset of the same task), as the fraction of the x-y action
variance left unexplained (1 - R^2, normalised units, the first chunk step) over the approach frames
(before the grasp); a policy that memorises its training scenes scores low there and high on new ones.
`direction`: the first N level-1 protocol pick episodes, first observation: where the first chunk's
first five actions take the gripper in x-y against where the target is (cosine). Every episode
starts from the same arm pose, so only the image can say which way to go: a policy that ignores it
moves the same way in every scene (the expert's first five actions: cosine 0.97 median).
`roles`: the first N level-1 protocol move_near episodes ("move A near B"), first observation, under
the episode's instruction and under the library's instruction with the roles swapped ("move B near
A", same scene): where the first chunk's first five actions go in x-y against where A and B are
(cosine to each). A policy that reads the roles goes to the object named first under both; one
that cannot tell the two sentences apart goes the same way under both.
`gripper`: the first N level-1 protocol episodes of SKILL, checkpoint only: the gripper command it
sends every step (1 open .. 0 closed; the expert sends only 1 or 0), how often it lies between
(0.2-0.8), and where the fingers are (x-y distance to the target, height above the table) at the
first step it commands closing (< 0.5); there, a fresh chunk's first gripper command from that
step's image and state, with the image swapped for the episode's first, and with the state swapped
for the first: which input says "close".
`grads`: gradient norms of L_act and L_scene per model part on one training batch of 32.
`where`: for a checkpoint trained with `--policy.target_loss_weight`, the first N level-1 protocol
episodes of SKILL (scenes it never trained on), first observation: the target head's estimate of
the target's and reference's x-y offset from the hand against the physics (the labels'
`frame_env_state`), and the error of guessing the protocol's mean offset instead. Small errors say
the action module's pooled feature knows where the named objects are; whether the actions use it is
what `reach` and `roles` then measure. With DATASET_ROOT, the first N SKILL episodes of that dataset
instead (its training scenes, rebuilt from their stored specs): small errors there and large ones on
the protocol say the head memorised its scenes. `--level=L` (2-4) reads level L's episodes, where
other objects share the table: it also says whether the target estimate lies nearer the named
object than every other object (a head that finds objects but not the named one answers a
distractor or their midpoint), and how often a constant answer (these scenes' mean offset) does: the floor.
"""

import re
import sys

USAGE = {  # command -> its positional arguments, as the docstring lists them ([optional])
    "consistency": ("CKPT", "DATASET_ROOT", "EPISODE"),
    "reach": ("CKPT", "SKILL", "N", "IMAGE_SIZE"),
    "stages": ("CKPT", "SKILL", "N", "IMAGE_SIZE", "[PROTOCOL_SEED]"),
    "fit": ("CKPT", "DATASET_ROOT", "FIRST_EPISODE", "N_EPISODES"),
    "direction": ("CKPT", "N", "IMAGE_SIZE"),
    "roles": ("CKPT", "N", "IMAGE_SIZE"),
    "gripper": ("CKPT", "SKILL", "N", "IMAGE_SIZE"),
    "grads": ("CKPT", "DATASET_ROOT"),
    "where": ("CKPT", "SKILL", "N", "IMAGE_SIZE", "[DATASET_ROOT]"),
}
INTEGERS = {"EPISODE", "N", "IMAGE_SIZE", "PROTOCOL_SEED", "FIRST_EPISODE", "N_EPISODES"}


def check_args(argv: list[str]) -> None:
    """Refuse a bad command line, naming what is valid, before torch and LeRobot load (8-18 s)."""
    from seawave_sim.scene import SKILLS

    if not argv or argv[0] not in USAGE:
        sys.exit(f"diagnose_policy.py: the first argument is one of {', '.join(USAGE)} (or --help); "
                 f"got {argv[0] if argv else 'nothing'!r}")
    names = USAGE[argv[0]]
    args = [a for a in argv[1:] if not a.startswith("--")]
    usage = f"usage: diagnose_policy.py {argv[0]} {' '.join(names)}"
    if not sum(not n.startswith("[") for n in names) <= len(args) <= len(names):
        sys.exit(f"{usage}; got {len(args)} argument(s): {args}")
    for name, value in zip((n.strip("[]") for n in names), args):
        if name in INTEGERS and not value.isdigit():
            sys.exit(f"{usage}; {name} is a whole number, got {value!r}")
        if name == "SKILL" and value not in SKILLS:
            sys.exit(f"{usage}; SKILL is one of {', '.join(SKILLS)}, got {value!r}")


if __name__ == "__main__":  # answered before torch and LeRobot load
    if sys.argv[1:2] in (["--help"], ["-h"]):
        print(__doc__)
        sys.exit(0)
    check_args(sys.argv[1:])

import numpy as np  # noqa: E402
import torch  # noqa: E402

from seawave_sim.threads import configure_threads  # noqa: E402

configure_threads()

from lerobot.datasets.lerobot_dataset import LeRobotDataset  # noqa: E402
from policy_traces import (  # noqa: E402
    RISE_STEPS, GripperTrace, Trace, fresh_actions, observation_batch, reads_wrist, stage_counts,
    traced_rollout)

from seawave_sim.benchmark import policies as pol  # noqa: E402
from seawave_sim.benchmark.protocol import protocol_episodes  # noqa: E402
from seawave_sim.datagen.replay import episode_records  # noqa: E402
from seawave_sim.env import SeaWaveEnv  # noqa: E402
from seawave_sim.lerobot_env import SeaWaveEnvConfig  # noqa: E402
from seawave_sim.scene import EpisodeSpec  # noqa: E402


def consistency(ckpt: str, root: str, ep: int) -> None:
    from seawave_sim.datagen.expert_noise import executed_actions

    record = episode_records(root)[ep]
    spec = EpisodeSpec.from_dict(record["spec"])
    size = spec.scene.camera.width
    wrist = reads_wrist(ckpt)
    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task=f"level_{spec.level}", image_size=size, wrist_camera=wrist), None)
    policy, pre, post, env_pre = (lp.policy, lp.processors["preprocessor"], lp.processors["postprocessor"],
                                  lp.processors["env_preprocessor"])
    ds = LeRobotDataset("local/diagnose", root=root, episodes=[ep])
    n = ds.meta.episodes[ep]["dataset_to_index"] - ds.meta.episodes[ep]["dataset_from_index"]
    print(f"episode {ep}: {spec.skill}, level {spec.level}, {spec.instruction!r}, {n} frames")

    policy.reset()  # training path: the dataset's frames
    from_dataset, demo = [], []
    for i in range(n):
        item = ds[i]
        batch = {k: v.unsqueeze(0) for k, v in item.items() if k.startswith("observation")}
        batch["task"] = [item["task"]]
        with torch.inference_mode():
            from_dataset.append(post(policy.select_action(pre(batch))).squeeze(0).numpy())
        demo.append(item["action"].numpy())

    # evaluation path: the env renders the stored spec and steps the recorded actions
    env = SeaWaveEnv(level=spec.level, skills=[spec.skill], image_size=size, episode_length=n, variant=spec.variant,
                     wrist_camera=wrist)
    obs, _ = env.reset(options={"episode_spec": spec})
    executed = executed_actions(record, np.array(demo))  # the demo's pushes, if it was generated with any
    policy.reset()
    from_env = []
    for i in range(n):
        o = observation_batch(obs)
        o["task"] = [env.task_description]
        o = env_pre(o)
        if i == 0:
            diff = (o["observation.images.front"][0] - ds[0]["observation.images.front"]).abs().mean()
            print(f"first image, env vs dataset: mean |diff| {float(diff):.4f} (video compression)")
        with torch.inference_mode():
            from_env.append(post(policy.select_action(pre(o))).squeeze(0).numpy())
        obs, *_ = env.step(executed[i])
    env.close()
    from_dataset, from_env, demo = map(np.array, (from_dataset, from_env, demo))
    print("mean |dataset path - env path| per dim", np.abs(from_dataset - from_env).mean(0).round(4))
    print("mean |prediction - demo| per dim     ", np.abs(from_dataset - demo).mean(0).round(4))
    print("mean |demo| per dim                  ", np.abs(demo).mean(0).round(4))


def reach(ckpt: str, skill: str, n: int, size: int, trace: bool = False) -> None:
    specs = [s for s in protocol_episodes("level_1", 95, image_size=size) if s.skill == skill][:n]
    wrist = reads_wrist(ckpt)
    env_cfg = SeaWaveEnvConfig(task="level_1", image_size=size, wrist_camera=wrist)
    for name in ("expert", ckpt):
        lp = pol.load_policy(name, env_cfg, None)
        kind = None if lp.kind == "checkpoint" else lp.kind
        print(lp.label, skill)
        for spec in specs:
            tr, rec = traced_rollout(Trace, lp, kind, spec, size, wrist)
            xy = np.linalg.norm(tr[:, :2] - tr[:, 4:6], axis=1)
            i = int(xy.argmin())
            print(f"   nearest x-y {100 * xy[i]:.1f} cm (start {100 * xy[0]:.1f}), {100 * (tr[i, 2] - tr[i, 6]):.1f} cm "
                  f"above it, opening there {tr[i, 3]:.3f}, smallest opening {tr[:, 3].min():.3f}, "
                  f"success {rec['success']}, {len(tr)} steps")
            if trace:  # every 3rd step: x-y distance to the target, height above it, finger opening (cm)
                print("     " + " ".join(f"{100 * xy[j]:.0f}/{100 * (tr[j, 2] - tr[j, 6]):.0f}/{100 * tr[j, 3]:.0f}"
                                         for j in range(0, len(tr), 3)))


def gripper(ckpt: str, skill: str, n: int, size: int) -> None:
    specs = [s for s in protocol_episodes("level_1", 95, image_size=size) if s.skill == skill][:n]
    wrist = reads_wrist(ckpt)
    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task="level_1", image_size=size, wrist_camera=wrist), None)

    def command(image_obs, state_obs, task) -> float:  # a fresh chunk's first gripper command
        return float(fresh_actions(lp, dict(image_obs, agent_pos=state_obs["agent_pos"]), task, 1)[0, -1])

    commands, swaps = [], []
    for spec in specs:
        tr, rec, obs = traced_rollout(GripperTrace, lp, None, spec, size, wrist, keep="observations")
        g, d, z, held = tr.T
        commands.append(g)
        close = int(np.argmax(g < 0.5)) if (g < 0.5).any() else None
        where = "never" if close is None else (f"step {close}, {100 * d[close]:.1f} cm from the target in x-y, "
                                                 f"TCP {100 * z[close]:.1f} cm above the table")
        if close is not None:  # which input says "close": that step's image with the first step's state, and back
            swap = (command(obs[close], obs[close], spec.instruction), command(obs[0], obs[close], spec.instruction),
                    command(obs[close], obs[0], spec.instruction))
            swaps.append(swap)
            where += "; fresh command {:.2f}, with the first image {:.2f}, with the first state {:.2f}".format(*swap)
        if not np.isnan(held).all():
            where += f"; handle between both fingers in {int(held.sum())} of {len(held)} steps"
        print(f"  {spec.target or spec.skill:12s} commands in (0.2, 0.8): {100 * ((g > 0.2) & (g < 0.8)).mean():3.0f} %; "
              f"first command to close: {where}; success {rec['success']}")
    if swaps:
        med = np.median(np.array(swaps), axis=0)
        print(f"  at the first close, median command: as seen {med[0]:.2f}; the step-0 image with that state "
              f"{med[1]:.2f}; that image with the step-0 state {med[2]:.2f} (1 open .. 0 closed)")
    g = np.concatenate(commands)
    print(f"{lp.label} {skill}: {len(g)} gripper commands, {100 * ((g > 0.2) & (g < 0.8)).mean():.1f} % in (0.2, 0.8); "
          f"quantiles 5/25/50/75/95 {np.round(np.quantile(g, [0.05, 0.25, 0.5, 0.75, 0.95]), 2).tolist()}")


def stages(ckpt: str, skill: str, n: int, size: int, protocol_seed: int | None = None) -> None:
    kw = {} if protocol_seed is None else {"protocol_seed": protocol_seed}
    specs = [s for s in protocol_episodes("level_1", 95, image_size=size, **kw) if s.skill == skill][:n]
    wrist = reads_wrist(ckpt)
    env_cfg = SeaWaveEnvConfig(task="level_1", image_size=size, wrist_camera=wrist)
    for name in ("expert", ckpt):
        lp = pol.load_policy(name, env_cfg, None)
        print(f"{lp.label} {skill}: per episode, first step grasped / hand's rise cm in the {RISE_STEPS} steps "
              "after it / max lift cm / set down on the table after the lift / released at the end / final gap cm "
              "(move_near) / moved cm / tilt deg / success")
        rises = []
        counts = stage_counts(lp, specs, size, wrist, verbose=True, rises=rises)
        print(f"  {lp.label}: " + ", ".join(f"{k} {v}/{len(specs)}" for k, v in counts.items())
              + (f"; the hand's rise after the grasp, median {100 * np.median(rises):.1f} cm" if rises else ""))


def training_dataset(policy, root: str, episodes: list[int]) -> LeRobotDataset:
    """The dataset as lerobot-train reads it for this policy (its history, t+1 frame and chunk)."""
    from lerobot.datasets.factory import resolve_delta_timestamps
    from lerobot.datasets.lerobot_dataset import LeRobotDatasetMetadata

    deltas = resolve_delta_timestamps(policy.config, LeRobotDatasetMetadata("local/diagnose", root=root))
    return LeRobotDataset("local/diagnose", root=root, episodes=episodes, delta_timestamps=deltas)


def training_batch(ds: LeRobotDataset, indices, pre) -> dict:
    """Dataset items as one preprocessed batch, collated as lerobot-train's DataLoader does and
    passed through the policy's preprocessor."""
    return pre(torch.utils.data.default_collate([ds[int(i)] for i in indices]))


def fit(ckpt: str, root: str, first: int, n: int) -> None:
    from lerobot_surfer.modeling_surfer import split_previous_action

    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task="level_1", wrist_camera=reads_wrist(ckpt)), None)
    policy, pre = lp.policy, lp.processors["preprocessor"]
    ds = training_dataset(policy, root, list(range(first, first + n)))
    keep = [i for i in range(len(ds)) if int(ds.hf_dataset[i]["frame_index"]) < 14]
    pred, true = [], []
    for start in range(0, len(keep), 32):
        batch = training_batch(ds, keep[start:start + 32], pre)
        with torch.inference_mode():
            pred.append(policy.predict_action_chunk(batch)[:, 0, :2])
        true.append(split_previous_action(policy.config, batch)[1][:, 0, :2])  # a_t, not a_{t-1}
    pred, true = torch.cat(pred), torch.cat(true)
    frame = torch.tensor([int(ds.hf_dataset[i]["frame_index"]) for i in keep])
    print(f"{ckpt}: episodes {first}..{first + n - 1} of {root}")
    # Frames 0-2 start from the same arm pose in every episode: only the image says where to go.
    for name, sel in (("first 3 frames", frame < 3), ("frames 3-13", frame >= 3)):
        p, t = pred[sel], true[sel]
        unexplained = ((p - t) ** 2).mean(0) / t.var(0)
        print(f"  {name} ({int(sel.sum())}): 1 - R^2 of x / y actions {unexplained[0]:.2f} / {unexplained[1]:.2f}")


def _first_moves(ckpt: str, skill: str, n: int, size: int, instructions=None):
    """For the first N level-1 protocol episodes of SKILL: (spec, gripper x-y at the start, x-y move of
    the first chunk's first five actions under each instruction). `instructions(spec)` lists the
    instructions to try (default: the episode's own)."""
    specs = [s for s in protocol_episodes("level_1", 95, image_size=size) if s.skill == skill][:n]
    wrist = reads_wrist(ckpt)
    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task="level_1", image_size=size, wrist_camera=wrist), None)
    for spec in specs:
        env = SeaWaveEnv(level=1, skills=[skill], image_size=size, wrist_camera=wrist)
        obs, _ = env.reset(options={"episode_spec": spec})
        texts = instructions(spec) if instructions else [env.task_description]
        moves = [fresh_actions(lp, obs, text)[:, :2].sum(0) for text in texts]
        env.close()
        yield spec, obs["agent_pos"][:2], moves


def _toward(move, start, obj) -> float:
    to = np.array([obj.x, obj.y]) - start
    return float(move @ to / (np.linalg.norm(move) * np.linalg.norm(to) + 1e-9))


def _named(spec, name):
    return next(ob for ob in spec.scene.objects if ob.name == name)


def direction(ckpt: str, n: int, size: int) -> None:
    for spec, start, (move,) in _first_moves(ckpt, "pick", n, size):
        target = _named(spec, spec.target)
        print(f"  {spec.target:12s} target at {np.round(100 * (np.array([target.x, target.y]) - start), 1)} cm, "
              f"first actions go {np.round(100 * move, 1)} cm: cosine {_toward(move, start, target):+.2f}")


def roles(ckpt: str, n: int, size: int) -> None:
    from seawave_sim.scene_gen import load_default_library

    by_roles = {(e["target"], e["reference"]): e["instruction"] for e in load_default_library()
                if e.get("level") == 1 and e.get("skill") == "move_near"}

    def both(spec):  # the episode's instruction, then the library's with the roles swapped (else rewritten)
        swapped = by_roles.get((spec.reference, spec.target))
        if swapped is None and (m := re.fullmatch(r"move (.+) near (.+)", spec.instruction)):
            swapped = f"move {m.group(2)} near {m.group(1)}"  # level 1's only form; a sentence not trained on
        return [spec.instruction] + ([swapped] if swapped else [])

    rows = []
    for spec, start, moves in _first_moves(ckpt, "move_near", n, size, both):
        if len(moves) < 2:
            print(f"  {spec.instruction!r}: no instruction with the roles swapped, skipped")
            continue
        a, b = _named(spec, spec.target), _named(spec, spec.reference)
        (m, m_swap), ab = moves, _toward(np.array([b.x, b.y]) - start, start, a)
        row = (_toward(m, start, a), _toward(m, start, b), _toward(m_swap, start, a), _toward(m_swap, start, b),
               100 * np.linalg.norm(m - m_swap))
        rows.append(row)
        seen = "library" if (spec.reference, spec.target) in by_roles else "rewritten"
        print(f"  {spec.instruction!r:42s} (A, B {ab:+.2f} apart as seen from the gripper): cosine to A {row[0]:+.2f}, "
              f"B {row[1]:+.2f}; swapped ({seen}) {both(spec)[1]!r}: A {row[2]:+.2f}, B {row[3]:+.2f}; the two moves differ "
              f"by {row[4]:.1f} cm")
    if rows:
        med = np.median(np.array(rows), axis=0)
        print(f"  median over {len(rows)}: as asked, cosine to A {med[0]:+.2f} / B {med[1]:+.2f}; swapped, A {med[2]:+.2f} "
              f"/ B {med[3]:+.2f}; moves differ by {med[4]:.1f} cm")


def where(ckpt: str, skill: str, n: int, size: int, root: str | None = None, level: int = 1) -> None:
    from lerobot.utils.constants import OBS_LANGUAGE_ATTENTION_MASK, OBS_LANGUAGE_TOKENS, OBS_STATE

    from seawave_sim.datagen.env_state import frame_env_state

    if root:
        specs = [EpisodeSpec.from_dict(r["spec"]) for r in episode_records(root)
                 if r["skill"] == skill and r["spec"]["level"] == level][:n]
    else:
        specs = [s for s in protocol_episodes(f"level_{level}", 95, image_size=size) if s.skill == skill][:n]
    wrist = reads_wrist(ckpt)
    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task=f"level_{level}", image_size=size, wrist_camera=wrist), None)
    policy, model = lp.policy, lp.policy.model
    if not hasattr(model, "target_head"):
        raise SystemExit(f"{ckpt} was trained without --policy.target_loss_weight: it has no target head")
    pre, env_pre = lp.processors["preprocessor"], lp.processors["env_preprocessor"]
    rows = []
    for spec in specs:
        env = SeaWaveEnv(level=level, skills=[skill], image_size=size, wrist_camera=wrist, variant=spec.variant)
        obs, _ = env.reset(options={"episode_spec": spec})
        o = observation_batch(obs)
        o["task"] = [env.task_description]
        tcp = env.sim.controller.state()[:3]
        others = [env.sim.object_pos(i)[:2] - tcp[:2] for i in range(len(env.sim.body_ids))
                  if i not in (env.target_index, env.reference_index)]
        b = pre(env_pre(o))
        k = policy.config.n_obs_steps
        with torch.inference_mode():
            text = model.encode_instruction(b[OBS_LANGUAGE_TOKENS], b[OBS_LANGUAGE_ATTENTION_MASK])
            frames = model.tokenize_frames([b[key] for key in policy.image_keys], text).unsqueeze(1).expand(-1, k, -1, -1)
            _, pooled = model.predict_action(frames, b[OBS_STATE].unsqueeze(1).expand(-1, k, -1), text, return_pooled=True)
            guess = model.target_estimate(frames, pooled)[0].numpy() / 10.0
        true = frame_env_state(env.sim, spec.skill, env.target_index, env.reference_index)
        rows.append((spec, guess, true, others))
        env.close()
    mean = np.mean([t[:6] for _, _, t, _ in rows], axis=0)
    for name, sl, flag in (("target", slice(0, 2), 6), ("reference", slice(3, 5), 7)):
        have = [(g, t) for _, g, t, _ in rows if t[flag] > 0]
        if not have:
            continue
        err = [100 * np.linalg.norm(g[sl] - t[sl]) for g, t in have]
        base = [100 * np.linalg.norm(mean[sl] - t[sl]) for _, t in have]
        print(f"{skill} {name}: x-y error of the head {np.median(err):.1f} cm median ({min(err):.1f}-{max(err):.1f}), "
              f"of the mean offset {np.median(base):.1f} cm; {len(have)} episodes")
        for (g, t), e in zip(have, err):
            print(f"   true {np.round(100 * t[sl], 1)} cm, head {np.round(100 * g[sl], 1)} cm: {e:.1f} cm off")
    both = [(g, t) for _, g, t, _ in rows if t[6] > 0 and t[7] > 0]
    if both:  # a head that sees both objects but cannot tell which is named answers their midpoint
        mid = [(t[0:2] + t[3:5]) / 2 for _, t in both]
        to_mid = [100 * np.linalg.norm(g[sl] - m) for (g, _), m in zip(both, mid) for sl in (slice(0, 2), slice(3, 5))]
        half = [100 * np.linalg.norm(t[0:2] - t[3:5]) / 2 for _, t in both]
        print(f"{skill}: both estimates from the midpoint of the two objects {np.median(to_mid):.1f} cm median; "
              f"half the distance between them {np.median(half):.1f} cm")
    crowded = [(g, t, o) for _, g, t, o in rows if t[6] > 0 and o]
    if crowded:  # levels 2-4: is the target estimate the named object's, or a distractor's?
        to_t = [100 * np.linalg.norm(g[0:2] - t[0:2]) for g, t, _ in crowded]
        to_o = [100 * min(np.linalg.norm(g[0:2] - x) for x in o) for g, _, o in crowded]
        gap_o = [100 * min(np.linalg.norm(t[0:2] - x) for x in o) for _, t, o in crowded]
        # the floor: one constant answer (these scenes' mean target offset) is often nearest the target,
        # because the layouts put targets where candidates stand
        floor = sum(np.linalg.norm(mean[0:2] - t[0:2]) < min(np.linalg.norm(mean[0:2] - x) for x in o)
                    for _, t, o in crowded)
        print(f"{skill} level {level}: target estimate {np.median(to_t):.1f} cm from the target, {np.median(to_o):.1f} cm "
              f"from the nearest other object (median; target to nearest other {np.median(gap_o):.1f} cm); nearer the "
              f"target than every other object in {sum(a < b for a, b in zip(to_t, to_o))} of {len(crowded)} "
              f"(the mean offset, a constant guess: {floor})")


def grads(ckpt: str, root: str) -> None:
    lp = pol.load_policy(ckpt, SeaWaveEnvConfig(task="level_1", wrist_camera=reads_wrist(ckpt)), None)
    policy, pre = lp.policy, lp.processors["preprocessor"]
    ds = training_dataset(policy, root, list(range(40)))
    batch = training_batch(ds, np.random.default_rng(0).choice(len(ds), 32, replace=False), pre)
    policy.train()
    torch.manual_seed(0)  # dropout and random shift: the same draw on every run
    act, scene, info = policy.model.losses(batch, policy._training_images(batch), policy._pad_mask(batch))
    print({k: round(v, 4) for k, v in info.items()})
    for name, loss in (("L_act", act.mean()), ("L_scene", None if scene is None else scene.mean())):
        if loss is None:
            continue
        policy.zero_grad()
        loss.backward(retain_graph=True)
        norms: dict[str, float] = {}
        for pname, p in policy.named_parameters():
            if p.grad is not None:
                part = pname.split(".")[1]
                norms[part] = norms.get(part, 0.0) + p.grad.pow(2).sum().item()
        print(f"  {name} gradient norm per part: " + ", ".join(f"{k} {v ** 0.5:.3f}" for k, v in norms.items()))


if __name__ == "__main__":
    if sys.argv[1] == "where":
        opts = [a for a in sys.argv[6:] if a.startswith("--level=")]
        rest = [a for a in sys.argv[6:] if a not in opts]
        where(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]), rest[0] if rest else None,
              int(opts[-1].split("=", 1)[1]) if opts else 1)
    elif sys.argv[1] == "direction":
        direction(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))
    elif sys.argv[1] == "gripper":
        gripper(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
    elif sys.argv[1] == "roles":
        roles(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]))
    elif sys.argv[1] == "grads":
        grads(sys.argv[2], sys.argv[3])
    elif sys.argv[1] == "fit":
        fit(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
    elif sys.argv[1] == "stages":
        stages(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]),
               int(sys.argv[6]) if len(sys.argv) > 6 else None)
    elif sys.argv[1] == "consistency":
        consistency(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    else:
        reach(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]), trace="--trace" in sys.argv[6:])
