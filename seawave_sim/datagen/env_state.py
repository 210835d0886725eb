"""Add `observation.environment_state` to a SeaWave dataset: where the instruction's objects are,
relative to the hand, at every frame, measured by replaying the episode's physics.

    python -m seawave_sim.datagen.env_state --root=data/l1_all96w_4k

Why: a policy trained on actions alone takes the cheaper route through its own state and never
learns to read *where* from the image (EXPERIMENTS series D, K). These are the privileged labels of
an auxiliary loss that asks it to (`--policy.target_loss_weight`). They are training labels only:
no policy reads them as input and the env does not provide them.

The value per frame, world frame, metres (LeRobot's `observation.environment_state` key, which its
normaliser leaves as is unless a policy maps ENV features):
    [target - tcp (x, y, z), reference - tcp (x, y, z), has_target, has_reference]
"target" is the instruction's object (the door handle for the door skills), "reference" the second
object of move_near; the offsets are 0 where the episode has none. Positions are the bodies' real
physics state: each episode is rebuilt from its stored spec and its recorded actions replayed
without rendering (physics is deterministic, so the recorded `observation.state` is checked
against the replay: an episode that does not replay exactly is an error, not a silent label).

Resumable: finished episodes are kept in `meta/environment_state.partial.npz` until every episode
is done; the parquet files and meta files are then rewritten (each atomically).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from seawave_sim.datagen.expert_noise import executed_actions
from seawave_sim.datagen.shards import EPISODES_FILE, read_jsonl

ENV_STATE_KEY = "observation.environment_state"
ENV_STATE_NAMES = ["target_dx", "target_dy", "target_dz", "reference_dx", "reference_dy", "reference_dz",
                   "has_target", "has_reference"]
DOOR_SKILLS = ("open_door", "close_door")
PARTIAL = "environment_state.partial.npz"
STATE_TOLERANCE = 1e-4  # max |replayed - recorded state|; replay is exact on one MuJoCo build


def frame_env_state(sim, skill: str, target: int | None, reference: int | None) -> np.ndarray:
    """The 8 numbers of one frame, from the simulation's current physics state."""
    tcp = sim.controller.state()[:3].astype(np.float64)
    out = np.zeros(8, dtype=np.float32)
    if skill in DOOR_SKILLS:
        out[0:3] = sim.data.geom_xpos[sim.model.geom("door_handle").id] - tcp
        out[6] = 1.0
    elif target is not None:
        out[0:3] = sim.object_pos(target) - tcp
        out[6] = 1.0
    if reference is not None:
        out[3:6] = sim.object_pos(reference) - tcp
        out[7] = 1.0
    return out


def replay_env_state(spec_dict: dict, actions: np.ndarray, states: np.ndarray) -> np.ndarray:
    """(T, 8) labels for one episode (`actions` as executed: expert_noise.executed_actions): frame t
    is measured before action t, as observation t was.
    The env rebuilds and steps the episode exactly as in generation, with no camera rendered."""
    from seawave_sim.env import SeaWaveEnv
    from seawave_sim.scene import EpisodeSpec

    spec = EpisodeSpec.from_dict(spec_dict)
    env = SeaWaveEnv(level=spec.level, skills=[spec.skill], episode_length=len(actions), variant=spec.variant,
                     front_camera=False, wrist_camera=False)
    try:
        obs, _ = env.reset(options={"episode_spec": spec})
        labels = np.zeros((len(actions), 8), dtype=np.float32)
        for t, action in enumerate(actions):
            err = float(np.abs(obs["agent_pos"] - states[t]).max())
            if err > STATE_TOLERANCE:
                raise RuntimeError(f"the replay departs from the recorded state at frame {t} (max error {err:.2e}): "
                                   "the dataset was made with another MuJoCo build or another scene")
            labels[t] = frame_env_state(env.sim, spec.skill, env.target_index, env.reference_index)
            obs, *_ = env.step(action)
        return labels
    finally:
        env.close()


def _column(table, name: str) -> np.ndarray:
    return np.stack(table[name].to_numpy(zero_copy_only=False)).astype(np.float64)


def _atomic_write(path: Path, write) -> None:
    tmp = path.with_name(path.name + ".tmp")
    write(tmp)
    os.replace(tmp, path)


def add_environment_state(root: str | Path, force: bool = False) -> dict:
    """Replay every episode of the dataset at `root` and write its labels into the dataset."""
    import pyarrow as pa
    import pyarrow.parquet as pq
    from tqdm import tqdm

    root = Path(root)
    info_path = root / "meta" / "info.json"
    if not info_path.is_file() or not (root / "meta" / EPISODES_FILE).is_file():
        raise FileNotFoundError(f"{root} is not a SeaWave dataset: it needs meta/info.json and meta/{EPISODES_FILE} "
                                "(made by seawave-generate)")
    info = json.loads(info_path.read_text())
    if ENV_STATE_KEY in info["features"] and not force:
        raise ValueError(f"{root} already holds {ENV_STATE_KEY}; pass --force=true to measure it again")
    records = {r["episode_index"]: r for r in read_jsonl(root / "meta" / EPISODES_FILE)}
    files = sorted((root / "data").glob("chunk-*/file-*.parquet"))
    tables = {f: pq.read_table(f) for f in files}
    episodes = sorted({int(e) for t in tables.values() for e in np.unique(t["episode_index"].to_numpy())})
    missing = [e for e in episodes if e not in records]
    if missing:
        raise ValueError(f"episodes {missing[:5]} have frames but no spec in meta/{EPISODES_FILE}")

    partial_path = root / "meta" / PARTIAL
    done: dict[int, np.ndarray] = {}
    if partial_path.is_file():
        with np.load(partial_path) as z:
            done = {int(k): z[k] for k in z.files}
    todo = [e for e in episodes if e not in done]
    frames = {}
    for t in tables.values():
        ep = t["episode_index"].to_numpy()
        acts, states, order = _column(t, "action"), _column(t, "observation.state"), t["frame_index"].to_numpy()
        for e in np.unique(ep):
            if int(e) in todo:
                k = np.flatnonzero(ep == e)
                k = k[np.argsort(order[k])]
                frames[int(e)] = (acts[k], states[k])

    def save_partial():
        _atomic_write(partial_path, lambda p: np.savez(open(p, "wb"), **{str(k): v for k, v in done.items()}))

    with tqdm(total=len(episodes), initial=len(done), desc="replaying physics", unit="episode") as bar:
        try:
            for n, e in enumerate(todo):
                acts, states = frames[e]
                done[e] = replay_env_state(records[e]["spec"], executed_actions(records[e], acts), states)
                bar.update()
                if (n + 1) % 200 == 0:
                    save_partial()
        finally:  # interrupted or failed: keep what is finished for the rerun
            if todo:
                save_partial()

    for f, t in tables.items():
        ep, order = t["episode_index"].to_numpy(), t["frame_index"].to_numpy()
        values = np.stack([done[int(e)][int(i)] for e, i in zip(ep, order)]).astype(np.float32)
        column = pa.array(list(values), type=pa.list_(pa.float32()))
        if ENV_STATE_KEY in t.column_names:
            t = t.drop_columns([ENV_STATE_KEY])
        t = t.append_column(ENV_STATE_KEY, column)
        _atomic_write(f, lambda p, t=t: pq.write_table(t, p))

    allv = np.concatenate([done[e] for e in episodes]).astype(np.float64)
    stats_path = root / "meta" / "stats.json"
    stats = json.loads(stats_path.read_text()) if stats_path.is_file() else {}
    stats[ENV_STATE_KEY] = {"mean": allv.mean(0).tolist(), "std": allv.std(0).tolist(), "min": allv.min(0).tolist(),
                            "max": allv.max(0).tolist(), "count": [len(allv)]}
    _atomic_write(stats_path, lambda p: p.write_text(json.dumps(stats, indent=4)))
    info["features"][ENV_STATE_KEY] = {"dtype": "float32", "shape": [8], "names": ENV_STATE_NAMES}
    _atomic_write(info_path, lambda p: p.write_text(json.dumps(info, indent=4)))
    partial_path.unlink(missing_ok=True)
    return {"episodes": len(episodes), "frames": len(allv)}


def main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", required=True, help="a dataset made by seawave-generate")
    parser.add_argument("--force", default="false", choices=["true", "false"], help="measure again if present")
    args = parser.parse_args(argv)
    out = add_environment_state(args.root, force=args.force == "true")
    print(f"{ENV_STATE_KEY}: {out['frames']} frames of {out['episodes']} episodes written to {args.root}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
