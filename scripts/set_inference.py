"""Write a copy of a Surfer checkpoint with other inference-only settings, to evaluate one trained
model several ways on the same episodes (`seawave-benchmark --policies='[OUT_A, OUT_B]'`).

    python scripts/set_inference.py CKPT OUT [--gripper_threshold=0.5|none] [--n_action_steps=N]
        [--temporal_ensemble_coeff=C|none]

The weights and the preprocessor are copied as they are. config.json gets the new values (checked by
SurferConfig's own validation before anything is written), the postprocessor gets or loses its
gripper-threshold step, and train_config.json's job name becomes "<job>@<step>,<setting>=<value>"
so that benchmark tables label the copy by what differs.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

SETTINGS = {  # inference-only SurferConfig fields: name -> parser of the flag's value
    "gripper_threshold": lambda v: None if v.lower() == "none" else float(v),
    "n_action_steps": int,
    "temporal_ensemble_coeff": lambda v: None if v.lower() == "none" else float(v),
}


def parse(argv: list[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", type=Path, help="a pretrained_model folder of a Surfer run")
    ap.add_argument("out", type=Path, help="the new folder (must not exist)")
    for name, conv in SETTINGS.items():
        ap.add_argument(f"--{name}", type=conv, default=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    changes = {k: getattr(args, k) for k in SETTINGS if hasattr(args, k)}
    if not changes:
        ap.error(f"give at least one setting to change: {', '.join('--' + k for k in SETTINGS)}")
    if not (args.checkpoint / "config.json").is_file():
        ap.error(f"{args.checkpoint} holds no config.json: give a checkpoint's pretrained_model folder")
    if json.loads((args.checkpoint / "config.json").read_text()).get("type") != "surfer":
        ap.error(f"{args.checkpoint} is not a Surfer checkpoint")
    if args.out.exists():
        ap.error(f"{args.out} exists: give a new folder")
    args.changes = changes
    return args


def postprocessor_steps(steps: list[dict], threshold: float | None) -> list[dict]:
    """The saved postprocessor's steps with the threshold step removed, then (when set) inserted
    right after the unnormaliser, as `make_surfer_pre_post_processors` builds it; the entry is
    written from the step itself (its registered name and `get_config`)."""
    from lerobot_surfer.processor_surfer import GripperThresholdProcessorStep as Step

    steps = [s for s in steps if s.get("registry_name") != Step._registry_name]
    if threshold is None:
        return steps
    at = next(i for i, s in enumerate(steps) if s.get("registry_name") == "unnormalizer_processor") + 1
    entry = {"registry_name": Step._registry_name, "config": Step(threshold).get_config()}
    return steps[:at] + [entry] + steps[at:]


def label(checkpoint: Path, changes: dict) -> str:
    from seawave_sim.benchmark.policies import policy_label

    return policy_label(str(checkpoint)) + "," + ",".join(f"{k}={v}" for k, v in changes.items())


def main(argv: list[str] | None = None) -> int:
    args = parse(sys.argv[1:] if argv is None else argv)
    import lerobot_surfer  # noqa: F401  (registers the surfer config and processor steps)
    from lerobot.configs.policies import PreTrainedConfig

    cfg = json.loads((args.checkpoint / "config.json").read_text())
    cfg.update(args.changes)
    tmp = args.out.with_name(args.out.name + ".partial")
    if tmp.exists():
        shutil.rmtree(tmp)
    shutil.copytree(args.checkpoint, tmp)
    (tmp / "config.json").write_text(json.dumps(cfg, indent=4))
    try:
        PreTrainedConfig.from_pretrained(tmp)  # SurferConfig's validation, before the copy counts
    except Exception as e:  # draccus wraps the config's ValueError: report the config's own message
        shutil.rmtree(tmp)
        print(f"set_inference: {e.__cause__ or e}", file=sys.stderr)
        return 2
    post = tmp / "policy_postprocessor.json"
    pipeline = json.loads(post.read_text())
    pipeline["steps"] = postprocessor_steps(pipeline["steps"], cfg.get("gripper_threshold"))
    post.write_text(json.dumps(pipeline, indent=2))
    train_cfg = tmp / "train_config.json"
    if train_cfg.is_file():
        tc = json.loads(train_cfg.read_text())
        tc["job_name"] = label(args.checkpoint, args.changes)
        train_cfg.write_text(json.dumps(tc, indent=4))
    tmp.rename(args.out)
    print(f"wrote {args.out}: {args.changes}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
