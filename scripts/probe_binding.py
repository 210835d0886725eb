"""Can Surfer's image and text path learn which object the words name? (docs/EXPERIMENTS.md, series V)

    OMP_NUM_THREADS=1 python scripts/probe_binding.py make OUT.npz --n=6000 [--split=train] [--seed=0] [--camera=wrist]
    OMP_NUM_THREADS=1 python scripts/probe_binding.py make OUT.npz --protocol --n=96 [--camera=wrist]
    OMP_NUM_THREADS=1 python scripts/probe_binding.py train TRAIN.npz TEST.npz --steps=3000 \\
        [--policy.token_learner_text=true] [--policy.film_instruction=true] [--json=OUT.json] [--save=OUT.pt]
    OMP_NUM_THREADS=1 python scripts/probe_binding.py text [--n=3000] [--json=OUT.json]

`make` renders scenes of levels 2-4 (skills with a target object) at reset (the ready pose), 96 px,
from the front camera or, with `--camera=wrist`, the hand camera (the one the hand-only policies read): the
frame, the instruction, where the instruction's objects are relative to the hand (the labels of
`--policy.target_loss_weight`) and where every object is. No expert runs, so thousands of scenes
take minutes. `--protocol` takes the first N protocol episodes of each level instead (test-split
instructions, never trained on). Resumable: rendered scenes are kept in OUT.partial.npz.

`train` builds the CPU preset's Surfer (configs/surfer_cpu.json, one frame, no scene prediction)
with `--policy.*` overrides, trains only its target head's loss through the whole path (CNN,
TokenLearner, the instruction's projection, AP's cross-attention, the pooled feature) and reports on
the held-out scenes how far the estimate of the named object lies from it, against guessing the
mean, and how often it lies nearer the named object than every other object (chance: 1/n).
A policy at levels 2-4 cannot act on the named object if this path cannot say where it is.
`--save=OUT.pt` keeps the trained SurferModel weights: `lerobot-train ... --policy.init_weights=OUT.pt`
starts a policy of the same architecture from them (bind first, then act; docs/EXPERIMENTS.md, series Y).

`text` asks the same of the words alone: can a linear map from the frozen text encoder's pooled
embedding name the target object, on new train-split episodes and on test-split instructions?
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

CPU_PRESET = Path(__file__).resolve().parents[1] / "configs" / "surfer_cpu.json"
TARGET_SKILLS = ("pick", "place", "move_near", "push_front", "push_aside", "knock_over")
IMAGE_SIZE = 96
MAX_OBJECTS = 8


def _specs(args):
    from seawave_sim.benchmark.protocol import protocol_episodes
    from seawave_sim.scene import Camera
    from seawave_sim.scene_gen import sample_episode

    if args.protocol:
        for level in (2, 3, 4):
            yield from protocol_episodes(f"level_{level}", args.n, image_size=IMAGE_SIZE)
        return
    rng = np.random.default_rng(args.seed)
    for i in range(args.n):
        level = int(rng.integers(2, 5))
        yield sample_episode(args.seed * 1_000_003 + i, level=level, skills=TARGET_SKILLS, split=args.split,
                             camera=Camera(IMAGE_SIZE, IMAGE_SIZE, False))


def make(args) -> None:
    from seawave_sim.datagen.env_state import frame_env_state
    from seawave_sim.env import SeaWaveEnv

    out = Path(args.out)
    partial = out.with_suffix(".partial.npz")
    specs = [s for s in _specs(args) if s.target is not None]
    keep = {k: list(v) for k, v in np.load(partial, allow_pickle=True).items()} if partial.exists() else \
        {"image": [], "text": [], "label": [], "objects": [], "level": [], "skill": []}
    wrist = args.camera == "wrist"
    env = SeaWaveEnv(level=2, image_size=IMAGE_SIZE, wrist_camera=wrist, front_camera=not wrist)
    try:
        for i, spec in enumerate(tqdm(specs, desc="scenes", unit="scene", initial=len(keep["text"]))):
            if i < len(keep["text"]):
                continue
            obs, _ = env.reset(options={"episode_spec": spec})
            sim = env.sim
            pos = np.full((MAX_OBJECTS, 2), np.nan, dtype=np.float32)
            for j in range(min(len(sim.body_ids), MAX_OBJECTS)):
                pos[j] = sim.object_pos(j)[:2]
            target_index = [o.name for o in spec.scene.objects].index(spec.target)
            pos[[0, target_index]] = pos[[target_index, 0]]  # the named object first
            keep["image"].append(obs["pixels"][args.camera])
            keep["text"].append(spec.instruction)
            keep["label"].append(frame_env_state(sim, spec.skill, env._target, env._reference))
            keep["objects"].append(pos)
            keep["level"].append(spec.level)
            keep["skill"].append(spec.skill)
            if len(keep["text"]) % 500 == 0:
                np.savez(partial, **{k: np.array(v) for k, v in keep.items()})
    finally:
        env.close()
    np.savez(out, camera=np.array(args.camera), **{k: np.array(v) for k, v in keep.items()})
    partial.unlink(missing_ok=True)
    print(f"wrote {out}: {len(keep['text'])} scenes")


def _config(overrides: dict):
    from lerobot.configs.types import FeatureType, PolicyFeature

    from lerobot_surfer.configuration_surfer import SurferConfig

    preset = json.loads(CPU_PRESET.read_text())["policy"]
    keep = {k: v for k, v in preset.items() if k not in ("type", "push_to_hub")}
    keep.update(use_scene_prediction=False, target_loss_weight=1.0, n_obs_steps=1)
    keep.update(overrides)
    feats = {"observation.images.front": PolicyFeature(FeatureType.VISUAL, (3, IMAGE_SIZE, IMAGE_SIZE)),
             "observation.state": PolicyFeature(FeatureType.STATE, (7,)),
             "observation.environment_state": PolicyFeature(FeatureType.ENV, (8,))}
    return SurferConfig(**keep, input_features=feats,
                        output_features={"action": PolicyFeature(FeatureType.ACTION, (7,))})


def _parse_overrides(rest: list[str]) -> dict:
    out = {}
    for arg in rest:
        if not arg.startswith("--policy.") or "=" not in arg:
            raise SystemExit(f"unknown argument {arg!r}: expected --policy.<field>=<json value>")
        key, value = arg[len("--policy."):].split("=", 1)
        try:
            out[key] = json.loads(value)
        except json.JSONDecodeError:
            out[key] = value
    return out


class Scenes:
    def __init__(self, path: str, tokenize):
        d = np.load(path, allow_pickle=True)
        self.image = torch.from_numpy(d["image"]).permute(0, 3, 1, 2).contiguous()  # uint8 (N, 3, H, W)
        tok = tokenize(list(d["text"]))
        self.tokens, self.mask = tok["input_ids"], tok["attention_mask"].bool()
        self.label = torch.from_numpy(d["label"]).float()
        self.objects = d["objects"]
        self.level, self.skill = d["level"], d["skill"]
        self.camera = str(d["camera"]) if "camera" in d else "front"  # files made before --camera are front

    def __len__(self):
        return len(self.label)

    def batch(self, idx):
        from lerobot.utils.constants import OBS_ENV_STATE, OBS_LANGUAGE_ATTENTION_MASK, OBS_LANGUAGE_TOKENS, OBS_STATE

        return {OBS_STATE: torch.zeros(len(idx), 7),  # every scene starts from the home pose: the normalised mean
                OBS_LANGUAGE_TOKENS: self.tokens[idx], OBS_LANGUAGE_ATTENTION_MASK: self.mask[idx],
                OBS_ENV_STATE: self.label[idx]}, self.image[idx].float() / 255.0


def _estimate(model, batch, image):
    """The target head's (B, 6) offsets (decimetres) for one frame per scene."""
    frames, states, text = model._encode_batch(batch, [image.unsqueeze(1)])
    return model.target_estimate(frames, model.predict_action(frames, states, text, return_pooled=True)[1])


def nearer_named(objects: np.ndarray, named_offset: np.ndarray, estimate: np.ndarray) -> np.ndarray:
    """Per scene: does the estimated offset from the hand lie nearer the named object (objects[:, 0],
    (x, y) in the world; NaN rows pad) than every other object? Offsets are from the hand, which
    `objects[:, 0] - named_offset` recovers."""
    hand = objects[:, 0] - named_offset
    d = np.linalg.norm(objects - hand[:, None] - estimate[:, None], axis=2)
    return np.nan_to_num(d[:, 1:], nan=np.inf).min(1) > d[:, 0]


@torch.no_grad()
def evaluate(model, scenes: Scenes, mean_offset: np.ndarray) -> dict:
    model.eval()
    est = []
    for i in range(0, len(scenes), 64):
        idx = torch.arange(i, min(i + 64, len(scenes)))
        batch, image = scenes.batch(idx)
        est.append(_estimate(model, batch, image)[:, :2].numpy() / 10.0)
    est = np.concatenate(est)
    true = scenes.label[:, :2].numpy()
    err = np.linalg.norm(est - true, axis=1)
    guess = np.linalg.norm(mean_offset[None] - true, axis=1)
    # offsets are from the hand, which starts at the same place in every scene: compare in that frame
    nearer = nearer_named(scenes.objects, true, est)
    n_obj = (~np.isnan(scenes.objects[:, :, 0])).sum(1)
    # the mean guess is nearer the named object more often than 1/n: targets stand where the layout
    # puts candidates (e.g. in front of a guard), so it is the floor to beat, not 1/n
    out = {"n": len(err), "error_cm": 100 * float(err.mean()), "mean_guess_cm": 100 * float(guess.mean()),
           "nearer": int(nearer.sum()),
           "nearer_mean_guess": int(nearer_named(scenes.objects, true, np.broadcast_to(mean_offset, est.shape)).sum()),
           "chance": float((1.0 / n_obj).mean())}
    for level in (2, 3, 4):
        m = scenes.level == level
        out[f"level_{level}"] = {"n": int(m.sum()), "error_cm": 100 * float(err[m].mean()),
                                 "nearer": int(nearer[m].sum())}
    out["per_skill_nearer"] = {s: f"{int(nearer[scenes.skill == s].sum())}/{int((scenes.skill == s).sum())}"
                               for s in sorted(set(scenes.skill))}
    return out


def train(args, overrides: dict) -> None:
    from lerobot_surfer.augment import random_shift
    from lerobot_surfer.modeling_surfer import SurferModel
    from lerobot_surfer.processor_surfer import SurferTokenizerProcessorStep

    torch.manual_seed(args.seed)
    cfg = _config(overrides)
    step = SurferTokenizerProcessorStep(tokenizer_name=cfg.text_model_name, max_length=cfg.tokenizer_max_length)
    tr, te = Scenes(args.train, step._tokenize_text), Scenes(args.test, step._tokenize_text)
    if tr.camera != te.camera:
        raise SystemExit(f"{args.train} holds the {tr.camera} camera and {args.test} the {te.camera} camera: "
                         "make both with the same --camera")
    model = SurferModel(cfg)
    params = [p for n, p in model.named_parameters() if p.requires_grad and not n.startswith("text_encoder.")]
    opt = torch.optim.AdamW(params, lr=cfg.optimizer_lr, weight_decay=cfg.optimizer_weight_decay)
    mean_offset = tr.label[:, :2].mean(0).numpy()
    gen = torch.Generator().manual_seed(args.seed)
    t0, curve = time.time(), []
    bar = tqdm(range(1, args.steps + 1), desc="updates", unit="update")
    for it in bar:
        model.train()
        idx = torch.randint(len(tr), (args.batch_size,), generator=gen)
        batch, image = tr.batch(idx)
        if cfg.random_shift_pad:
            image = random_shift(image.unsqueeze(1), cfg.random_shift_pad)[:, 0]
        loss = model.target_loss(_estimate(model, batch, image), batch).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        if it % 50 == 0:
            bar.set_postfix(loss=f"{loss.item():.3f}")
        if it % args.eval_every == 0 or it == args.steps:
            res = evaluate(model, te, mean_offset)
            curve.append({"step": it, "loss": loss.item(), "error_cm": res["error_cm"], "nearer": res["nearer"]})
            tqdm.write(f"step {it}: loss {loss.item():.3f}, held-out error {res['error_cm']:.1f} cm "
                       f"(mean guess {res['mean_guess_cm']:.1f}), nearer {res['nearer']}/{res['n']} "
                       f"(mean guess {res['nearer_mean_guess']}, 1/n {res['chance']:.0%})")
    train_sub = Scenes.__new__(Scenes)  # the same measure on as many training scenes
    k = min(len(te), len(tr))
    for name in ("image", "tokens", "mask", "label"):
        setattr(train_sub, name, getattr(tr, name)[:k])
    for name in ("objects", "level", "skill"):
        setattr(train_sub, name, getattr(tr, name)[:k])
    result = {"overrides": overrides, "steps": args.steps, "batch_size": args.batch_size,
              "train_scenes": len(tr), "wall_min": (time.time() - t0) / 60, "held_out": evaluate(model, te, mean_offset),
              "training_scenes": evaluate(model, train_sub, mean_offset), "curve": curve}
    print(json.dumps({k: v for k, v in result.items() if k != "curve"}, indent=1))
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1))
    if args.save:
        torch.save({"state_dict": model.state_dict(), "overrides": overrides, "camera": tr.camera,
                    "steps": args.steps}, args.save)
        print(f"wrote {args.save}: start a policy from it with --policy.init_weights={args.save} "
              f"(and --policy.cameras='[\"{tr.camera}\"]' plus the overrides above)")


def text_probe(args) -> None:
    """How well does the frozen text encoder's pooled embedding name the target? A linear classifier
    (the target's catalog id) trained on train-split instructions, scored per level on new
    train-split episodes and on test-split ones (the protocol's phrasings, never trained on)."""
    from lerobot_surfer.encoders import TextEncoder
    from lerobot_surfer.processor_surfer import SurferTokenizerProcessorStep
    from seawave_sim.scene_gen import sample_episode

    name = json.loads(CPU_PRESET.read_text())["policy"]["text_model_name"]
    step = SurferTokenizerProcessorStep(tokenizer_name=name, max_length=32)
    encoder = TextEncoder(name, frozen=True)
    rng = np.random.default_rng(args.seed)

    def episodes(split: str, n: int, base: int):
        return [sample_episode(base + i, level=int(rng.integers(2, 5)), skills=TARGET_SKILLS, split=split)
                for i in tqdm(range(n), desc=f"{split} instructions", unit="ep")]

    def embed(specs) -> torch.Tensor:
        texts = [s.instruction for s in specs]
        out = []
        for i in range(0, len(texts), 128):
            tok = step._tokenize_text(texts[i:i + 128])
            out.append(encoder(tok["input_ids"], tok["attention_mask"].bool()))
        return torch.cat(out)

    train, new, test = episodes("train", args.n, 0), episodes("train", args.n_test, 10**7), episodes("test", args.n_test, 2 * 10**7)
    classes = sorted({s.target for s in train + new + test})
    label = lambda specs: torch.tensor([classes.index(s.target) for s in specs])  # noqa: E731
    x, y = embed(train), label(train)
    mean, std = x.mean(0), x.std(0) + 1e-6
    clf = torch.nn.Linear(x.shape[1], len(classes))
    opt = torch.optim.LBFGS(clf.parameters(), max_iter=500, line_search_fn="strong_wolfe")

    def closure():
        opt.zero_grad()
        loss = torch.nn.functional.cross_entropy(clf((x - mean) / std), y) + 1e-3 * clf.weight.pow(2).sum()
        loss.backward()
        return loss

    opt.step(closure)
    result = {"text_model": name, "classes": len(classes), "train_instructions": len(train)}
    with torch.no_grad():
        for tag, specs in (("train_split_new_episodes", new), ("test_split", test)):
            hit = (clf((embed(specs) - mean) / std).argmax(1) == label(specs)).numpy()
            levels = np.array([s.level for s in specs])
            result[tag] = {f"level_{lv}": f"{int(hit[levels == lv].sum())}/{int((levels == lv).sum())}" for lv in (2, 3, 4)}
    print(json.dumps(result, indent=1))
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1))


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    m = sub.add_parser("make")
    m.add_argument("out")
    m.add_argument("--n", type=int, default=6000, help="scenes (with --protocol: per level)")
    m.add_argument("--split", choices=("train", "test"), default="train")
    m.add_argument("--seed", type=int, default=0)
    m.add_argument("--protocol", action="store_true")
    m.add_argument("--camera", choices=("front", "wrist"), default="front")
    t = sub.add_parser("train")
    t.add_argument("train")
    t.add_argument("test")
    t.add_argument("--steps", type=int, default=3000)
    t.add_argument("--batch_size", type=int, default=32)
    t.add_argument("--eval_every", type=int, default=500)
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--json", default=None)
    t.add_argument("--save", default=None, help="write the trained SurferModel weights here (.pt)")
    x = sub.add_parser("text")
    x.add_argument("--n", type=int, default=3000, help="train-split instructions to fit on")
    x.add_argument("--n_test", type=int, default=600, help="episodes of each held-out set")
    x.add_argument("--seed", type=int, default=0)
    x.add_argument("--json", default=None)
    args, rest = p.parse_known_args(argv)
    torch.set_num_threads(1)
    if args.cmd == "text":
        if rest:
            p.error(f"unknown arguments {rest}")
        text_probe(args)
    elif args.cmd == "make":
        if rest:
            p.error(f"unknown arguments {rest}")
        make(args)
    else:
        overrides = _parse_overrides(rest)
        _config(overrides)  # a bad override fails here, before the scenes are read
        train(args, overrides)


if __name__ == "__main__":
    main()
