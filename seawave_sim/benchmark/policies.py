"""Policies the benchmark can run, all through LeRobot's own `rollout()`.

A LeRobot checkpoint is loaded with LeRobot's factories. The built-ins (the scripted expert, the
blind floor and the random policy) are not nn.Modules and the expert needs the simulator's
privileged state, so they are env wrappers that replace whatever action arrives (`Driver`) and
the rollout is given a `NullPolicy` whose output they ignore: one loop, one success/step
accounting, for every kind of policy. Inside an async vector env they run in the sub-env's worker.

Every policy has a fingerprint (a hash of a checkpoint's weights, config and processor files; of
a built-in's source), and finished episodes are only reused for the same fingerprint: a checkpoint
retrained at the same path is evaluated again, never silently read back.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from torch import nn

from seawave_sim.blind import DEFAULT_PROGRAM, PROGRAMS, BlindPolicy
from seawave_sim.policies import RandomPolicy, ScriptedExpert
from seawave_sim.scene import SpecError

BUILTIN = ("expert", "blind", "random")
# what a built-in's behaviour is made of: its fingerprint hashes these sources
_BUILTIN_SOURCES = {"expert": ("skills",), "blind": ("blind.py",), "random": ("policies.py",)}


def is_builtin(spec: str) -> bool:
    """expert, blind, random, or blind:<program> (one of seawave_sim.blind.PROGRAMS, e.g. to measure
    another floor program through the same protocol)."""
    if spec in BUILTIN:
        return True
    if spec.startswith("blind:"):
        if spec[6:] not in PROGRAMS:
            raise SpecError(f"unknown blind program {spec[6:]!r} in {spec!r}; valid: {', '.join(PROGRAMS)}")
        return True
    return False


def _blind_program(kind: str) -> str:
    return kind[6:] if kind.startswith("blind:") else DEFAULT_PROGRAM


class Driver(gym.Wrapper):
    """Runs the built-in expert or random policy inside the env, ignoring the incoming action;
    with `driver_kind` None it passes actions through (a checkpoint drives). The kind is switched
    with `VectorEnv.set_attr`, so one vector env (one set of worker processes) serves every policy."""

    def __init__(self, env: gym.Env, kind: str | None = None, seed: int = 0):
        super().__init__(env)
        self.driver_kind, self.base_seed = kind, seed
        self._policy = None

    def reset(self, *, seed=None, options=None):
        obs, info = self.env.reset(seed=seed, options=options)
        if self.driver_kind == "expert":
            self._policy = ScriptedExpert(self.env)
        elif self.driver_kind == "random":  # seeded per episode: results never depend on batching
            self._policy = RandomPolicy(self.env.action_space, seed=[self.base_seed, seed or 0])
        elif self.driver_kind and self.driver_kind.split(":")[0] == "blind":
            self._policy = BlindPolicy(_blind_program(self.driver_kind))
        else:
            self._policy = None
        self._obs = obs
        return obs, info

    def step(self, action):
        if isinstance(self._policy, BlindPolicy):  # it gets agent_pos and nothing else
            action = self._policy.act({"agent_pos": self._obs["agent_pos"]})
        elif self._policy is not None:
            action = self._policy.act(self._obs)
        out = self.env.step(action)
        self._obs = out[0]
        return out


class NullPolicy(nn.Module):
    """Stands in for a policy in `rollout()` when a `Driver` chooses the actions."""

    def reset(self) -> None:
        pass

    def select_action(self, batch: dict) -> torch.Tensor:
        n = batch["observation.state"].shape[0]
        return torch.zeros(n, 7)


def _identity(x):
    return x


@dataclass
class LoadedPolicy:
    label: str
    kind: str  # expert | blind | blind:<program> | random | checkpoint
    path: str | None = None
    policy: Any = None
    processors: dict = field(default_factory=dict)  # rollout's four processor pipelines
    fingerprint: str = ""  # what finished episodes are keyed by (see policy_fingerprint)

    def rollout_kwargs(self) -> dict:
        if self.kind != "checkpoint":
            return dict(policy=NullPolicy(), env_preprocessor=_identity, env_postprocessor=_identity,
                        preprocessor=_identity, postprocessor=_identity)
        return dict(policy=self.policy, **self.processors)


def resolve_checkpoint(path: str) -> Path:
    """Accept the `pretrained_model` folder, a checkpoint step folder or a training output folder."""
    p = Path(path).expanduser()
    for c in (p, p / "pretrained_model", p / "checkpoints" / "last" / "pretrained_model"):
        if (c / "config.json").is_file():
            return c
    raise SpecError(f"policy {path!r} is neither a built-in ({', '.join(BUILTIN)}) nor a LeRobot checkpoint "
                    f"folder (no config.json in {p}, {p}/pretrained_model or {p}/checkpoints/last/pretrained_model)")


def _run_and_step(path: Path) -> tuple[str, str, str | None]:
    """(run folder name, real step, job name) of a checkpoint; `last` resolved to its step."""
    p = path.resolve()  # .../<run>/checkpoints/<step>/pretrained_model, symlinks followed
    parts = p.parts
    job = None
    cfg = p / "train_config.json"
    if cfg.is_file():
        try:
            job = json.loads(cfg.read_text()).get("job_name") or None
        except (OSError, json.JSONDecodeError):
            job = None
    if len(parts) >= 4 and parts[-1] == "pretrained_model" and parts[-3] == "checkpoints":
        return parts[-4], parts[-2], job
    return (p.name if p.name != "pretrained_model" else p.parent.name), "", job


def policy_label(spec: str, qualify: bool = False) -> str:
    """"<run>@<step>" for a checkpoint: the training job's name (the run folder's when it has
    none; both with `qualify`) and the real step its `last` link points to."""
    if is_builtin(spec):
        return spec
    run, step, job = _run_and_step(resolve_checkpoint(spec))
    name = f"{run}:{job}" if (qualify and job and job != run) else (job or run)
    return f"{name}@{step}" if step else name


def check_policies(specs: list[str]) -> list[str]:
    """Validate every policy before any episode runs; returns unique labels."""
    if not specs:
        raise SpecError("--policies is empty; give e.g. '[expert,blind,random,outputs/train/act/checkpoints/last]'")
    labels = [policy_label(s) for s in specs]
    if len(set(labels)) < len(labels):  # e.g. two runs of the same preset: name the run folders too
        labels = [policy_label(s, qualify=True) for s in specs]
    dup = {x for x in labels if labels.count(x) > 1}
    if dup:
        raise SpecError(f"two policies share the label {sorted(dup)}; point at distinct checkpoint folders")
    return labels


def camera_inputs(spec: str) -> list[str]:
    """The cameras a policy reads: ["front", "wrist"] from a checkpoint's `observation.images.*`
    input features; none for the built-ins (they do not look)."""
    if is_builtin(spec):
        return []
    cfg = json.loads((resolve_checkpoint(spec) / "config.json").read_text())
    prefix = "observation.images."
    return sorted(k[len(prefix):] for k in cfg.get("input_features") or {} if k.startswith(prefix))


def policy_fingerprint(spec: str) -> str:
    """sha256 (16 hex) over a checkpoint folder's files (weights, config, processors), or over a
    built-in policy's source files."""
    h = hashlib.sha256()
    if is_builtin(spec):
        h.update(spec.encode())  # blind:<program> differs from blind by its program
        root = Path(__file__).resolve().parent.parent
        files = sorted(f for name in _BUILTIN_SOURCES[spec.split(":")[0]] for f in
                       ((root / name).rglob("*.py") if (root / name).is_dir() else [root / name]))
    else:
        files = sorted(f for f in resolve_checkpoint(spec).resolve().iterdir() if f.is_file())
    for f in files:
        h.update(f.name.encode())
        with f.open("rb") as fh:
            for chunk in iter(lambda: fh.read(1 << 20), b""):
                h.update(chunk)
    return h.hexdigest()[:16]


def load_policy(spec: str, env_cfg, device: str | None = None, label: str | None = None) -> LoadedPolicy:
    label = label or policy_label(spec)
    if is_builtin(spec):
        return LoadedPolicy(label, spec, fingerprint=policy_fingerprint(spec))
    from lerobot.configs.policies import PreTrainedConfig
    from lerobot.envs.factory import make_env_pre_post_processors
    from lerobot.policies.factory import make_policy, make_pre_post_processors
    from lerobot.utils.import_utils import register_third_party_plugins

    register_third_party_plugins()  # as lerobot-eval does: plugin policy types such as `surfer`

    path = resolve_checkpoint(spec)
    cfg = PreTrainedConfig.from_pretrained(path)
    cfg.pretrained_path = path
    if device:
        cfg.device = device
    policy = make_policy(cfg=cfg, env_cfg=env_cfg)
    policy.eval()
    pre, post = make_pre_post_processors(
        policy_cfg=cfg, pretrained_path=str(path),
        preprocessor_overrides={"device_processor": {"device": str(policy.config.device)}},
    )
    env_pre, env_post = make_env_pre_post_processors(env_cfg=env_cfg, policy_cfg=cfg)
    return LoadedPolicy(label, "checkpoint", str(path), policy,
                        dict(env_preprocessor=env_pre, env_postprocessor=env_post,
                             preprocessor=pre, postprocessor=post), policy_fingerprint(spec))


def seed_everything(seed: int) -> None:
    """Checkpoint policies may sample (ACT's VAE prior is not sampled at eval, diffusion is)."""
    torch.manual_seed(seed)
    np.random.seed(seed % 2**32)
