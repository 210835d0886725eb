"""Clear errors for LeRobot command lines that LeRobot itself reports confusingly.

LeRobot treats a `--policy.path` that is not an existing folder as a Hub repo id, so a mistyped
checkpoint folder ends in `HFValidationError: Repo id must be in the form 'repo_name' or
'namespace/repo_name'` and a draccus `ParsingError`, never saying that the folder is missing.
LeRobot's parser cannot be changed from a plugin, but `lerobot-eval` and `lerobot-train` import
the plugins (lerobot_policy_surfer) before they parse, so the plugin runs `check_command_line()`:
for those two programs a `--policy.path` that is neither a folder nor a valid repo id exits
with one line naming the folder and the checkpoints that do exist nearby. `lerobot-eval` of a
checkpoint that reads the hand camera on `--env.type=seawave` without `--env.wrist_camera=true`
exits naming the flag (LeRobot would fail mid-rollout with `KeyError: 'observation.images.wrist'`);
so does one that reads the front camera with `--env.front_camera=false`.
"""

from __future__ import annotations

import sys
from pathlib import Path

PROGRAMS = ("lerobot-eval", "lerobot-train")
SAVED = "checkpoints/last/pretrained_model"


def _flag_values(argv: list[str], flag: str) -> list[str]:
    out = []
    for i, a in enumerate(argv):
        if a.startswith(flag + "="):
            out.append(a.split("=", 1)[1])
        elif a == flag and i + 1 < len(argv):
            out.append(argv[i + 1])
    return out


def _is_repo_id(value: str) -> bool:
    from huggingface_hub.errors import HFValidationError
    from huggingface_hub.utils import validate_repo_id

    try:
        validate_repo_id(value)
    except HFValidationError:
        return False
    return True


def _nearby_checkpoints(path: Path, limit: int = 5) -> list[str]:
    anc = path.parent
    while not anc.exists() and anc != anc.parent:
        anc = anc.parent
    found: list[Path] = []
    for pattern in (SAVED, f"*/{SAVED}", f"*/*/{SAVED}"):  # shallow: never walk a whole disk
        found += sorted(anc.glob(pattern))
    return [str(p) for p in found[:limit]]


def policy_path_problem(value: str) -> str | None:
    """Why `--policy.path=value` cannot work, or None (fine, or LeRobot's own error is clear)."""
    p = Path(value).expanduser()
    if p.is_dir():
        if (p / "config.json").is_file():
            return None
        inner = [q for q in (p / SAVED, p / "pretrained_model") if (q / "config.json").is_file()]
        if inner:
            return f"--policy.path={value} is a folder without config.json; the saved policy is in {inner[0]}"
        return None
    if p.exists() or _is_repo_id(value):  # a file, or maybe a Hub repo: LeRobot says what is wrong
        return None
    msg = (f"--policy.path={value}: no such folder, and not a Hub repo id ('namespace/name'). "
           f"lerobot-train saves policies as <output_dir>/{SAVED}")
    near = _nearby_checkpoints(p)
    return msg + (f"; found: {', '.join(near)}" if near else "")


# camera -> (its --env flag, whether SeaWave renders it unless told otherwise)
CAMERA_FLAGS = {"front": ("--env.front_camera", True), "wrist": ("--env.wrist_camera", False)}


def camera_problem(argv: list[str]) -> str | None:
    """A SeaWave evaluation of a checkpoint that reads a camera the env was told not to render."""
    import json

    if "seawave" not in _flag_values(argv, "--env.type"):
        return None
    rendered = {}
    for name, (flag, default) in CAMERA_FLAGS.items():
        values = _flag_values(argv, flag)
        rendered[name] = values[-1].lower() in ("true", "1") if values else default
    for value in _flag_values(argv, "--policy.path"):
        cfg = Path(value).expanduser() / "config.json"
        try:
            features = json.loads(cfg.read_text()).get("input_features") or {}
        except (OSError, ValueError):
            continue  # a Hub id or an unreadable folder: nothing to say here
        for name, (flag, _) in CAMERA_FLAGS.items():
            if f"observation.images.{name}" in features and not rendered[name]:
                what = "the hand camera" if name == "wrist" else "the front camera"
                return (f"{value} reads observation.images.{name} ({what}); add {flag}=true "
                        "(SeaWave renders a camera only when asked)")
    return None


def check_command_line(argv: list[str] | None = None, prog: str | None = None) -> None:
    argv = sys.argv if argv is None else argv
    prog = prog or (Path(argv[0]).name if argv else "")
    if prog not in PROGRAMS:
        return
    for value in _flag_values(argv[1:], "--policy.path"):
        problem = policy_path_problem(value)
        if problem:
            print(f"{prog}: error: {problem}", file=sys.stderr)
            raise SystemExit(2)
    problem = camera_problem(argv[1:]) if prog == "lerobot-eval" else None
    if problem:
        print(f"{prog}: error: {problem}", file=sys.stderr)
        raise SystemExit(2)
