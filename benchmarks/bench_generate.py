"""seawave-generate throughput and the planned expert's success rate per skill.

    MUJOCO_GL=egl python benchmarks/bench_generate.py success --per_skill 20 --levels 1 2 3 4
    MUJOCO_GL=egl python benchmarks/bench_generate.py throughput --episodes 24 --workers 1 2 --ray_cpus 2

`success`: planned-expert attempts per skill (no recording), success rate and failure reasons.
`throughput`: the full pipeline (plan, physics, render, encode, merge) at 224x224, 10 Hz, into a
temporary dataset; episodes kept per minute, time per stage per episode, bytes per episode.
`merge`: the end of every run, LeRobot's `aggregate_datasets` over the committed shards, timed
with and without file packing (`--pack_files`) on N copies of one real shard (96 px, both
cameras, levels 1-4: the reproduction's settings), and the frames of both layouts compared.

    MUJOCO_GL=egl OMP_NUM_THREADS=1 python benchmarks/bench_generate.py merge --image_size 96 --shards 50 100 200

`pushes`: the scripted expert pushes every catalog object the physical rules allow to be pushed,
alone on a table at 5 placements, and counts clean pushes (the basis of the push exclusions in
seawave_sim/data/skill_exclusions.yaml).

    MUJOCO_GL=egl python benchmarks/bench_generate.py pushes
"""

import argparse
import json
import os
import shutil
import statistics
import tempfile
import time
from collections import Counter
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("SVT_LOG", "1")

from seawave_sim.datagen.config import GenerateConfig
from seawave_sim.datagen.episode import make_spec, run_attempt
from seawave_sim.planning import PlannerConfig
from seawave_sim.scene import SKILLS


def success(args) -> None:
    rows = {}
    for skill in args.skills:
        cfg = GenerateConfig(levels=args.levels, skills=[skill], image_size=32, seed=args.seed)
        ok, reasons, plan, steps = 0, Counter(), [], []
        for slot in range(args.per_skill):
            spec, seed = make_spec(cfg, slot, 0)
            a = run_attempt(spec, seed, 32, cfg.episode_length, PlannerConfig(), scripted=args.scripted)
            ok += a.success
            if not a.success:
                reasons[a.reason] += 1
            plan.append(a.timing["plan_s"])
            steps.append(len(a.actions))
        rows[skill] = {"success": ok, "attempts": args.per_skill, "rate": ok / args.per_skill,
                       "failures": dict(reasons), "plan_s_mean": statistics.mean(plan), "steps_mean": statistics.mean(steps)}
        print(f"{skill:12s} {ok:3d}/{args.per_skill} = {100 * ok / args.per_skill:5.1f}%  "
              f"plan {statistics.mean(plan):.3f} s/ep  {statistics.mean(steps):5.1f} steps  {dict(reasons) or ''}", flush=True)
    total = sum(r["success"] for r in rows.values()), sum(r["attempts"] for r in rows.values())
    print(f"{'all':12s} {total[0]:3d}/{total[1]} = {100 * total[0] / total[1]:5.1f}%")
    _save(args, {"success_scripted" if args.scripted else "success": rows})


def throughput(args) -> None:
    from seawave_sim.datagen.generate import generate

    results = {}
    runs = [("local", w) for w in args.workers] + ([("ray", args.ray_cpus)] if args.ray_cpus else [])
    for backend, w in runs:  # the Ray run starts a private local cluster of w CPUs (counted in its wall time)
        tmp = Path(tempfile.mkdtemp(prefix="bench_generate_"))
        cfg = GenerateConfig(repo_id="local/bench", root=str(tmp / "ds"), num_episodes=args.episodes,
                             levels=args.levels, skills=args.skills, image_size=args.image_size,
                             num_workers=w, seed=args.seed, vcodec=args.vcodec, progress=False,
                             streaming_encoding=not args.no_streaming, backend=backend)
        t0 = time.perf_counter()
        s = generate(cfg)
        wall = time.perf_counter() - t0  # includes worker start-up and the final merge
        c = s["counts"]
        attempts = sum(c["attempts"].values())
        kept = s["episodes"]
        per_ep = {k: v / attempts for k, v in c["timing"].items() if k != "encode_s"}
        per_ep["encode_s"] = c["timing"].get("encode_s", 0.0) / max(kept, 1)
        r = {"backend": backend, "workers": w, "kept": kept, "attempts": attempts, "wall_s": wall,
             "episodes_per_min": 60 * kept / wall, "per_episode_s": per_ep,
             "bytes_per_episode": s["dataset_bytes"] / max(kept, 1),
             "frames_per_episode": sum(json.loads(x)["length"] for x in
                                       (tmp / "ds" / "meta" / "seawave_episodes.jsonl").read_text().splitlines()) / max(kept, 1)}
        key = str(w) if backend == "local" else f"ray{w}"
        results[key] = r
        stages = "  ".join(f"{k[:-2]} {v:.3f}" for k, v in per_ep.items())
        print(f"{backend} workers={w}: {kept} kept / {attempts} attempts in {wall:.1f} s = {r['episodes_per_min']:.1f} episodes/min; "
              f"per episode (s, per attempt; encode per kept): {stages}; {r['bytes_per_episode'] / 1e3:.0f} KB/episode, "
              f"{r['frames_per_episode']:.1f} frames/episode", flush=True)
        shutil.rmtree(tmp, ignore_errors=True)
    _save(args, {"throughput": results})


def merge(args) -> None:
    from dataclasses import asdict

    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from seawave_sim.datagen.merge import merge_into
    from seawave_sim.datagen.shards import EPISODES_FILE, SHARD_FILE, folder_bytes, generate_shard

    tmp = Path(tempfile.mkdtemp(prefix="bench_merge_"))
    cfg = GenerateConfig(repo_id="local/bench_merge", levels=[1, 2, 3, 4], image_size=args.image_size,
                         wrist_camera=True, expert_orientation="commanded", seed=args.seed, progress=False,
                         **({"shard_size": args.shard_size} if args.shard_size else {}))
    size = cfg.shard_size
    t0 = time.perf_counter()
    generate_shard(asdict(cfg), list(range(size)), str(tmp / "seed"))
    one = next((tmp / "seed").glob("shard-*"))
    print(f"one shard of {size} episodes generated in {time.perf_counter() - t0:.0f} s", flush=True)
    results = {}
    for n in args.shards:
        work = tmp / f"work{n}"
        for i in range(n):  # copies with their own slots: the merge only reads the shard files
            dst = work / f"shard-{i * size:07d}"
            shutil.copytree(one, dst)
            info = json.loads((dst / "meta" / SHARD_FILE).read_text())
            info["slots"] = list(range(i * size, (i + 1) * size))
            (dst / "meta" / SHARD_FILE).write_text(json.dumps(info))
            recs = [json.loads(x) for x in (dst / "meta" / EPISODES_FILE).read_text().splitlines()]
            (dst / "meta" / EPISODES_FILE).write_text("".join(json.dumps({**r, "slot": i * size + j}) + "\n"
                                                              for j, r in enumerate(recs)))
        shards = sorted(work.glob("shard-*"))
        row, frames = {"episodes": n * size, "shard_size": size}, {}
        for pack in (False, True):
            if pack and n > args.max_packed:
                continue
            root = tmp / f"out{n}_{'packed' if pack else 'per_shard'}"
            t0 = time.perf_counter()
            merge_into(root, cfg.repo_id, shards, cfg.identity(), pack_files=pack)
            wall = time.perf_counter() - t0
            mp4s = len(list(root.rglob("*.mp4")))
            ds = LeRobotDataset(cfg.repo_id, root=root)
            last = ds[ds.num_frames - 1]
            frames[pack] = [last[k] for k in ds.meta.video_keys]
            key = "packed" if pack else "per_shard"
            row[key] = {"merge_s": wall, "mp4_files": mp4s, "parquet_files": len(list((root / "data").rglob("*.parquet"))),
                        "bytes": folder_bytes(root)}
            print(f"{n} shards ({n * size} episodes), {key}: merge {wall:.1f} s, {mp4s} mp4 files", flush=True)
            if args.keep and not pack and n == max(args.shards):
                shutil.rmtree(args.keep, ignore_errors=True)
                shutil.move(root, args.keep)  # e.g. for bench_train.py --sample_cost against a packed dataset
            shutil.rmtree(root, ignore_errors=True)
        if len(frames) == 2:
            row["last_frame_equal"] = all(bool((a == b).all()) for a, b in zip(frames[False], frames[True]))
            row["speedup"] = row["packed"]["merge_s"] / row["per_shard"]["merge_s"]
            print(f"  packed / per-shard = {row['speedup']:.1f}x; last frame identical: {row['last_frame_equal']}", flush=True)
        results[f"{n}x{size}"] = row
        shutil.rmtree(work, ignore_errors=True)
    shutil.rmtree(tmp, ignore_errors=True)
    _save(args, {"merge": results})


PUSH_PLACES = [(0.40, 0.05, 0.3), (0.50, -0.12, 2.0), (0.45, 0.15, -1.0), (0.36, -0.15, 1.2), (0.52, 0.1, -2.5)]
PUSH_TABLES = ["table_00", "table_03", "table_06", "table_04", "table_09"]


def pushes(args) -> None:
    from seawave_sim.catalog import load_catalog
    from seawave_sim.env import SeaWaveEnv
    from seawave_sim.policies import ScriptedExpert
    from seawave_sim.scene import Camera, EpisodeSpec, ObjectPlacement, SceneSpec

    rows = {}
    for o in load_catalog().objects.values():
        for skill in ("push_front", "push_aside"):
            if skill not in o.allowed_skills():
                continue
            outcomes = []
            for (x, y, yaw), table in zip(PUSH_PLACES, PUSH_TABLES):
                spec = EpisodeSpec(level=1, skill=skill, target=o.id, instruction=skill,
                                   scene=SceneSpec(table=table, objects=(ObjectPlacement(o.id, x, y, yaw),),
                                                   camera=Camera(16, 16)))
                env = SeaWaveEnv(level=1, image_size=16, episode_specs=[spec])
                obs, _ = env.reset(options={"episode_spec": spec})
                expert = ScriptedExpert(env)
                for _ in range(env._max_episode_steps):
                    obs, _, term, trunc, _ = env.step(expert.act(obs))
                    if term or trunc:
                        break
                rec = env.episode_record
                outcomes.append("ok" if rec["success"] else ",".join(rec["target_faults"]) or "fail")
                env.close()
            rows[f"{o.id}/{skill}"] = outcomes
            print(f"{o.id:16s} {skill:10s} {sum(x == 'ok' for x in outcomes)}/5  {outcomes}", flush=True)
    _save(args, {"pushes": rows})


def _save(args, result) -> None:
    out = Path(__file__).with_name("generate_results.json")
    old = json.loads(out.read_text()) if out.exists() else {}
    for k, v in result.items():  # merge per-skill / per-worker rows with earlier runs
        old[k] = {**old.get(k, {}), **{str(kk): vv for kk, vv in v.items()}}
    old.setdefault("commands", {})[args.mode] = vars(args)
    out.write_text(json.dumps(old, indent=1, default=str))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["success", "throughput", "pushes", "merge"])
    p.add_argument("--skills", nargs="+", default=list(SKILLS))
    p.add_argument("--levels", nargs="+", type=int, default=[1])
    p.add_argument("--per_skill", type=int, default=20)
    p.add_argument("--episodes", type=int, default=24)
    p.add_argument("--workers", nargs="+", type=int, default=[1, 2])
    p.add_argument("--ray_cpus", type=int, default=0, help="throughput: also --backend=ray on a local cluster of N CPUs")
    p.add_argument("--image_size", type=int, default=224)
    p.add_argument("--vcodec", default="libsvtav1")
    p.add_argument("--no_streaming", action="store_true", help="throughput: PNG frames, then encode per episode")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--shards", nargs="+", type=int, default=[50, 100], help="merge: shard counts to merge")
    p.add_argument("--max_packed", type=int, default=200, help="merge: time packing only up to this many shards")
    p.add_argument("--shard_size", type=int, default=0, help="merge: episodes per shard (default: seawave-generate's)")
    p.add_argument("--keep", default="", help="merge: keep the largest unpacked result in this folder")
    p.add_argument("--scripted", action="store_true", help="success mode: the skills' waypoint expert instead")
    args = p.parse_args()
    {"success": success, "throughput": throughput, "pushes": pushes, "merge": merge}[args.mode](args)


if __name__ == "__main__":
    main()
