"""Run protocol episodes with LeRobot's rollout, resumably, on one shared vector env.

Every sub-env holds the whole run's episode list and `rollout(seeds=...)` passes episode indices
as reset seeds: SeaWaveEnv plays `episode_specs[seed]`, so the episode a sub-env plays is fixed by
its index, not by which worker or batch it lands in. The vector env's workers are started once
per benchmark run and serve every task and policy (see `Driver`).
Each finished episode is appended to a JSONL at once; a rerun skips the episodes found there
for the same policy fingerprint, episode and settings. Besides LeRobot's success flag, a record
keeps the env's own account of the episode (`SeaWaveEnv.episode_record`: paper success, physics
error, MuJoCo warnings, what was disturbed), read from the frozen sub-envs after each rollout.
"""

from __future__ import annotations

import json
import multiprocessing
import time
from pathlib import Path

import mujoco
import torch

from seawave_sim.benchmark.policies import Driver, LoadedPolicy, seed_everything
from seawave_sim.benchmark.protocol import spec_hash
from seawave_sim.scene import EpisodeSpec


def load_records(path: Path) -> list[dict]:
    if not path.is_file():
        return []
    out = []
    for line in path.read_text(encoding="utf-8").splitlines():
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            continue  # a line cut short by a kill: that episode simply reruns
    return out


WORKER_MODULES = ["seawave_sim.env", "seawave_sim.benchmark.policies", "seawave_sim.benchmark.runner"]


def make_driver_env(flat: list[EpisodeSpec], env_kwargs: dict, protocol_seed: int):
    """One sub-env: SeaWaveEnv over the run's episode list, inside a `Driver` (also what each Ray
    task builds, seawave_sim/benchmark/ray_backend.py). `level` only passes validation: each
    episode spec carries its own."""
    from seawave_sim.env import SeaWaveEnv
    from seawave_sim.threads import configure_threads

    configure_threads()  # a worker imports torch (Driver): one thread, not one per core
    return Driver(SeaWaveEnv(level=flat[0].level, episode_specs=flat, **env_kwargs), None, protocol_seed)


class EpisodePool:
    """All tasks' episodes behind one lazily started vector env of `n_envs` sub-envs."""

    def __init__(self, episodes: dict[str, list[EpisodeSpec]], n_envs: int = 2, use_async: bool = True,
                 env_kwargs: dict | None = None, protocol_seed: int = 0):
        self.flat: list[EpisodeSpec] = []
        self.offset: dict[str, int] = {}
        for t, specs in episodes.items():
            self.offset[t] = len(self.flat)
            self.flat += specs
        self.n_envs, self.use_async = n_envs, use_async
        self.env_kwargs, self.protocol_seed = env_kwargs or {}, protocol_seed
        self._vec = None

    def vec(self):
        if self._vec is None:
            import gymnasium as gym
            from lerobot.envs.utils import freeze_after_episode_end

            flat, kw, seed = self.flat, self.env_kwargs, self.protocol_seed
            fns = [freeze_after_episode_end(lambda: make_driver_env(flat, kw, seed)) for _ in range(self.n_envs)]
            if self.use_async and self.n_envs > 1:
                # forkserver (as LeRobot's own lazy async env), not fork: once this process has
                # rendered (a sync run, a test session) a forked worker inherits Mesa llvmpipe's
                # locks and can hang in its first render
                # the fork server imports what a worker needs once; each worker forks from it
                # ready (measured: workers up 8.5 -> 6.5 s, BENCHMARKS.md)
                multiprocessing.get_context("forkserver").set_forkserver_preload(WORKER_MODULES)
                self._vec = gym.vector.AsyncVectorEnv(fns, context="forkserver")
            else:
                self._vec = gym.vector.SyncVectorEnv(fns)
        return self._vec

    def close(self) -> None:
        if self._vec is not None:
            self._vec.close()
            self._vec = None


def run_task(lp: LoadedPolicy, task: str, pool: EpisodePool, records_path: Path, progress=None) -> list[dict]:
    """All of a task's episodes for one policy (finished ones are read back from records_path)."""
    from lerobot.scripts.lerobot_eval import rollout

    base, specs, hashes, setting, done, todo = pending(lp, task, pool, records_path)
    if todo:
        vec = pool.vec()
        vec.set_attr("driver_kind", None if lp.kind == "checkpoint" else lp.kind)
        n = vec.num_envs
        with records_path.open("a", encoding="utf-8") as f:
            for start in range(0, len(todo), n):
                idx = todo[start : start + n]
                seeds = [base + k for k in idx + [idx[-1]] * (n - len(idx))]  # pad; extras dropped
                seed_everything(pool.protocol_seed * 100003 + base + idx[0])
                t0 = time.time()
                with torch.no_grad():
                    data = rollout(env=vec, seeds=seeds, **lp.rollout_kwargs())
                env_recs = list(vec.get_attr("episode_record"))  # the frozen sub-envs' episodes
                for rec in _records(data, idx, specs, hashes, lp, task, time.time() - t0, setting, env_recs):
                    f.write(json.dumps(rec, sort_keys=True) + "\n")
                    done[(rec["episode"], rec["spec_hash"])] = rec
                f.flush()
                if progress:
                    progress(lp.label, task, len(specs) - len(todo) + start + len(idx), len(specs))
    return [done[(k, hashes[k])] for k in range(len(specs))]


def pending(lp: LoadedPolicy, task: str, pool: EpisodePool, records_path: Path):
    """(offset, specs, spec hashes, setting, finished records by (episode, hash), episodes to run)
    of one policy's task: finished means recorded for the same policy, fingerprint and settings."""
    base = pool.offset[task]
    specs = _task_specs(pool, task)
    hashes = [spec_hash(s) for s in specs]
    setting = {k: pool.env_kwargs.get(k) for k in ("image_size", "episode_length")}
    setting["mujoco"] = mujoco.__version__  # another physics release is another experiment: rerun
    done = {(r["episode"], r["spec_hash"]): r for r in load_records(records_path)
            if r.get("policy") == lp.label and r.get("fingerprint") == lp.fingerprint and r.get("task") == task
            and r.get("setting") == setting}
    todo = [k for k in range(len(specs)) if (k, hashes[k]) not in done]
    return base, specs, hashes, setting, done, todo


def _task_specs(pool: EpisodePool, task: str) -> list[EpisodeSpec]:
    starts = sorted(pool.offset.values()) + [len(pool.flat)]
    base = pool.offset[task]
    return pool.flat[base : starts[starts.index(base) + 1]]


ENV_FIELDS = ("paper_success", "physics_error", "mujoco_warnings", "disturbed", "target_faults", "success_step")


def _records(data: dict, idx: list[int], specs, hashes, lp: LoadedPolicy, task: str, batch_s: float, setting: dict,
             env_recs: list[dict]):
    first_done = torch.argmax(data["done"].to(int), dim=1)  # argmax returns the first True
    for b, k in enumerate(idx):
        n = int(first_done[b]) + 1
        env_rec = env_recs[b] or {}
        success = bool(data["success"][b, :n].any())
        if env_rec and bool(env_rec.get("success")) != success:  # two accounts of one episode disagree
            raise RuntimeError(f"{lp.label} {task} episode {k}: rollout success {success} but env record {env_rec}")
        yield {
            "policy": lp.label, "fingerprint": lp.fingerprint, "task": task, "episode": k, "spec_hash": hashes[k],
            "level": specs[k].level, "variant": specs[k].variant, "skill": specs[k].skill,
            "instruction": specs[k].instruction,
            "success": success, "steps": n, **{f: env_rec.get(f) for f in ENV_FIELDS},
            "batch_s": round(batch_s, 3), "setting": setting, "spec": specs[k].to_dict(),
        }
