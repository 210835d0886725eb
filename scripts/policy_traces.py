"""Rollouts of a checkpoint (or expert, blind, random) through LeRobot's own rollout, with the physics
state recorded every control step: the measuring part of scripts/diagnose_policy.py, which holds the
command line and one function per diagnostic (docs/EXPERIMENTS.md, series B, D, I, J and AC)."""

import gymnasium as gym
import lerobot.scripts.lerobot_eval as le
import numpy as np
import torch
from lerobot.envs.utils import freeze_after_episode_end, preprocess_observation

from seawave_sim.benchmark import policies as pol
from seawave_sim.benchmark.policies import Driver
from seawave_sim.env import SeaWaveEnv
from seawave_sim.skills.move_near import gap


def observation_batch(obs: dict) -> dict:
    """One env observation (every camera it renders) as LeRobot's rollout hands it to the policy."""
    return preprocess_observation({"pixels": {k: v[None] for k, v in obs["pixels"].items()},
                                   "agent_pos": obs["agent_pos"][None]})


def fresh_actions(lp, obs: dict, task: str, n: int = 5) -> np.ndarray:
    """The first n actions (env units) of a chunk predicted afresh from one observation, through the
    checkpoint's processors (its action queue untouched)."""
    pre, post, env_pre = (lp.processors[k] for k in ("preprocessor", "postprocessor", "env_preprocessor"))
    o = observation_batch(obs)
    o["task"] = [task]
    with torch.inference_mode():
        chunk = lp.policy.predict_action_chunk(pre(env_pre(o)))
    return np.stack([post(chunk[:, j]).squeeze(0).numpy() for j in range(min(n, chunk.shape[1]))])


def reads_wrist(ckpt: str) -> bool:
    """Whether the checkpoint reads the hand camera (then the env must render it)."""
    return "wrist" in pol.camera_inputs(ckpt)


class Trace(gym.Wrapper):
    """Records TCP xyz, gripper opening and the target's position after every reset and step."""

    def reset(self, **kw):
        out = self.env.reset(**kw)
        self.trace = []
        self._log(out[0])
        return out

    def step(self, action):
        out = self.env.step(action)
        self._log(out[0])
        return out

    def _log(self, obs) -> None:
        e = self.env.unwrapped
        target = e.sim.object_pos(e.target_index) if e.target_index is not None else np.zeros(3)
        self.trace.append([*obs["agent_pos"][:3], obs["agent_pos"][-1], *target])


def traced_rollout(wrapper, lp, kind, spec, size: int, wrist: bool, keep: str | None = None):
    """One episode through LeRobot's rollout with `wrapper` recording state: (trace array, env record),
    and the wrapper's attribute `keep` as a third item when asked."""
    make = lambda: wrapper(Driver(SeaWaveEnv(level=1, image_size=size, episode_specs=[spec], wrist_camera=wrist),
                                  kind, 0))
    vec = gym.vector.SyncVectorEnv([freeze_after_episode_end(make)])
    with torch.no_grad():
        le.rollout(env=vec, seeds=[0], **lp.rollout_kwargs())
    tr, rec = np.array(vec.get_attr("trace")[0], dtype=float), vec.get_attr("episode_record")[0]
    kept = vec.get_attr(keep)[0] if keep else None
    vec.close()
    return (tr, rec, kept) if keep else (tr, rec)


class GripperTrace(gym.Wrapper):
    """Records, before every step, the gripper command and where the TCP is against the target, and
    the observation the command answered."""

    def reset(self, **kw):
        self.trace = []
        out = self.env.reset(**kw)
        self.observations = [out[0]]
        return out

    def step(self, action):
        from seawave_sim.skills.door import handle_held

        e = self.env.unwrapped
        tcp = e.sim.controller.tcp_pose()[0]
        door = e.target_index is None  # the door skills: the handle is the target
        goal = e.sim.data.geom_xpos[e.sim.model.geom("door_handle").id] if door else e.sim.object_pos(e.target_index)
        self.trace.append([float(np.asarray(action).reshape(-1)[-1]), float(np.linalg.norm(tcp[:2] - goal[:2])),
                           tcp[2] - e.sim.table_z, float(handle_held(e.sim)) if door else np.nan])
        out = self.env.step(action)
        self.observations.append(out[0])
        return out


RISE_STEPS = 5  # control steps after the first grasp over which the hand's rise is measured (the expert lifts after 1)


class StageTrace(gym.Wrapper):
    """Records, every control step, the physics state a grasping skill's stages are judged on."""

    def reset(self, **kw):
        out = self.env.reset(**kw)
        self.trace = []
        self._log()
        return out

    def step(self, action):
        out = self.env.step(action)
        self._log()
        return out

    def _log(self) -> None:
        e = self.env.unwrapped
        s, t, r = e.sim, e.target_index, e.reference_index
        moved = lambda o: float(np.linalg.norm(s.object_pos(o)[:2] - s.initial_object_pos[o][:2]))
        self.trace.append([s.grasped(t), s.object_bottom_z(t) - s.table_z, s.touching(t, "gripper"),
                           s.on_table(t), gap(s, t, r) if r is not None else np.nan, moved(t), s.object_tilt(t),
                           s.grasped(r) if r is not None else np.nan,  # the wrong object of the two named
                           moved(r) if r is not None else np.nan,
                           s.controller.tcp_pose()[0][2] - s.table_z])


def stage_counts(lp, specs, size: int, wrist: bool, verbose: bool = False, rises: list | None = None) -> dict[str, int]:
    """How many of `specs` (grasping-skill episodes) `lp` takes through each stage, judged on the
    physics state StageTrace records every control step. `rises`, if given, gets for each grasped
    episode how far the hand (TCP) rose in the RISE_STEPS control steps after the first grasp: a
    hand that hovers there (place and move_near, series AC) averages the way up and the way down."""
    kind = None if lp.kind == "checkpoint" else lp.kind
    counts = dict(grasped=0, lifted_5cm=0, set_down=0, released=0, success=0)
    for spec in specs:
        tr, rec = traced_rollout(StageTrace, lp, kind, spec, size, wrist)
        grasped, lift, held, on_table, gaps, moved, tilt, ref_grasped, ref_moved, tcp_z = tr.T
        g = int(np.argmax(grasped > 0)) if grasped.any() else None
        rise = None if g is None else float(tcp_z[g:g + RISE_STEPS + 1].max() - tcp_z[g])
        if rise is not None and rises is not None:
            rises.append(rise)
        top = int(lift.argmax())
        set_down = bool(lift.max() >= 0.05 and on_table[top:].any())
        released = not held[-1]
        for k, v in (("grasped", g is not None), ("lifted_5cm", lift.max() >= 0.05), ("set_down", set_down),
                     ("released", released and g is not None), ("success", bool(rec["success"]))):
            counts[k] += int(v)
        if verbose:
            print(f"   {spec.target:14s} {g if g is not None else '-':>3} "
                  f"{'    -' if rise is None else f'{100 * rise:5.1f}'} {100 * lift.max():5.1f} {set_down!s:5} "
                  f"{released!s:5} {100 * gaps[-1]:6.1f} {100 * moved[-1]:5.1f} {tilt[-1]:5.1f} {rec['success']} "
                  f"({len(tr) - 1} steps)" + ("" if spec.reference is None else
                  f"; reference {spec.reference}: grasped {bool(np.nan_to_num(ref_grasped).any())}, "
                  f"moved {100 * ref_moved[-1]:.1f} cm"))
    return counts
