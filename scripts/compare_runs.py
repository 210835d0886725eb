"""Paired comparison of two `seawave-benchmark` runs on the same protocol episodes.

    python scripts/compare_runs.py RUN_A RUN_B [--rule=clean|paper] [--by_skill] [--policy_a=LABEL] [--policy_b=LABEL]

RUN_A and RUN_B are benchmark output folders (or their `episodes.jsonl`), each holding one policy,
or several with `--policy_a` / `--policy_b` naming the one to take (e.g. `--policy_b=blind` from a
run of the floor, which holds expert, blind and random).
Episodes are paired by (task, episode) and must be the same episode in both runs: the same
instruction, skill, table, objects and door (the camera may differ, e.g. blind rendered at 32 px
against a policy at 96 px). Episodes only one run has are left out and counted. Per level and
pooled over levels 2-4 it prints each run's k/n with the Wilson interval, the difference A - B
with Newcombe's interval for paired proportions (his method 10: the hybrid score interval with
the pairs' correlation), the discordant pairs (solved by A only / by B only) and the exact McNemar
p-value on them. This is the comparison docs/EXPERIMENTS.md uses between runs.

Several runs pool: RUN_A and RUN_B may each be a comma-separated list, paired in order (two seeds
of A on the protocol and the validation episodes against the same two of B: 190 pairs from two
95-episode sets). A single RUN_B is paired with every RUN_A (e.g. the blind floor, on the same
episodes as each).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

from seawave_sim.benchmark.protocol import wilson

RULES = {"clean": "success", "paper": "paper_success"}


def load(path: str, policy: str | None = None) -> dict:
    p = Path(path)
    p = p / "episodes.jsonl" if p.is_dir() else p
    if not p.is_file():
        raise FileNotFoundError(f"{path}: no episodes.jsonl (give a seawave-benchmark output folder or the file)")
    runs = defaultdict(dict)
    for line in p.read_text().splitlines():
        if line.strip():
            r = json.loads(line)
            runs[r["policy"]][(r["task"], r["episode"])] = r
    if policy is not None:
        if policy not in runs:
            raise ValueError(f"{p} holds no policy {policy!r}; it holds {sorted(runs)}")
        return runs[policy]
    if len(runs) != 1:
        raise ValueError(f"{p} holds {len(runs)} policies ({sorted(runs)}): name one with --policy_a / --policy_b")
    return next(iter(runs.values()))


def same_episode(a: dict, b: dict) -> bool:
    sa, sb = dict(a["spec"]["scene"]), dict(b["spec"]["scene"])
    sa.pop("camera", None), sb.pop("camera", None)
    return (a["instruction"], a["skill"], a.get("level")) == (b["instruction"], b["skill"], b.get("level")) and sa == sb


def paired_newcombe(both: int, only_a: int, only_b: int, neither: int) -> tuple[float, float, float]:
    """p_A - p_B and its 95 % interval for paired binary outcomes (Newcombe 1998, method 10)."""
    n = both + only_a + only_b + neither
    pa, pb = (both + only_a) / n, (both + only_b) / n
    la, ua = wilson(both + only_a, n)
    lb, ub = wilson(both + only_b, n)
    den = (both + only_a) * (only_b + neither) * (both + only_b) * (only_a + neither)
    # the pairs' phi coefficient, shrunk by n/2 towards 0 where positive, as Newcombe does
    ad_bc = both * neither - only_a * only_b
    phi = (max(ad_bc - n / 2, 0.0) if ad_bc > 0 else ad_bc) / math.sqrt(den) if den > 0 else 0.0
    d = pa - pb
    lo = math.sqrt(max(0.0, (pa - la) ** 2 - 2 * phi * (pa - la) * (ub - pb) + (ub - pb) ** 2))
    hi = math.sqrt(max(0.0, (ua - pa) ** 2 - 2 * phi * (ua - pa) * (pb - lb) + (pb - lb) ** 2))
    return d, d - lo, d + hi


def mcnemar_exact(only_a: int, only_b: int) -> float:
    m = only_a + only_b
    if m == 0:
        return 1.0
    tail = sum(math.comb(m, i) for i in range(min(only_a, only_b) + 1)) / 2 ** m
    return min(1.0, 2 * tail)


def compare(a: dict, b: dict, rule: str = "clean", by_skill: bool = False) -> list[str]:
    key = RULES[rule]
    shared = sorted(set(a) & set(b))
    for k in shared:
        if not same_episode(a[k], b[k]):
            raise ValueError(f"{k[0]} episode {k[1]} is not the same episode in both runs "
                             f"({a[k]['instruction']!r} against {b[k]['instruction']!r}, or a different scene)")
    groups = defaultdict(list)
    for k in shared:
        groups[k[0]].append(k)
        if k[0] in ("level_2", "level_3", "level_4"):
            groups["levels 2-4"].append(k)
        if by_skill:
            groups[f"{k[0]} / {a[k]['skill']}"].append(k)
    pa, pb = (" + ".join(dict.fromkeys(r["policy"] for r in run.values())) for run in (a, b))
    lines = [f"A = {pa}, B = {pb}; {rule} success; {len(shared)} paired episodes "
             f"({len(set(a) - set(b))} only in A, {len(set(b) - set(a))} only in B)", "",
             "| episodes | A | B | A - B, paired 95 % | A only / B only | McNemar p |", "|---|---|---|---|---|---|"]
    for name in sorted(groups, key=lambda g: (g.split(" / ")[0].replace("levels 2-4", "level_5"), g)):
        ks = groups[name]
        sa = [bool(a[k][key]) for k in ks]
        sb = [bool(b[k][key]) for k in ks]
        both = sum(x and y for x, y in zip(sa, sb))
        oa = sum(x and not y for x, y in zip(sa, sb))
        ob = sum(y and not x for x, y in zip(sa, sb))
        n = len(ks)
        d, lo, hi = paired_newcombe(both, oa, ob, n - both - oa - ob)
        cells = []
        for k in (sum(sa), sum(sb)):
            w = wilson(k, n)
            cells.append(f"{k}/{n} = {100 * k / n:.1f} [{100 * w[0]:.1f}, {100 * w[1]:.1f}]")
        lines.append(f"| {name} | {cells[0]} | {cells[1]} | {100 * d:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}] "
                     f"| {oa} / {ob} | {mcnemar_exact(oa, ob):.3f} |")
    return lines


def load_pooled(paths: str, policy: str | None, n: int | None = None) -> dict:
    """The runs of a comma-separated list, their keys (task, episode) made (task, episode, i) by
    their place i in it; a single run is repeated n times (to pair one floor with several runs)."""
    runs = [load(p, policy) for p in paths.split(",") if p]
    if n is not None and len(runs) == 1:
        runs = runs * n
    if n is not None and len(runs) != n:
        raise ValueError(f"{len(runs)} runs in RUN_B for {n} in RUN_A: give as many (paired in order) or one")
    return {(*k, i): r for i, run in enumerate(runs) for k, r in run.items()}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_a", help="a benchmark output folder, or several comma-separated (pooled)")
    ap.add_argument("run_b", help="the same, paired in order with RUN_A's; or one for all of them")
    ap.add_argument("--rule", default="clean", help=f"which success: one of {list(RULES)}")
    ap.add_argument("--by_skill", action="store_true", help="also one row per level and skill")
    ap.add_argument("--policy_a", help="the policy label to take from RUN_A when it holds several")
    ap.add_argument("--policy_b", help="the policy label to take from RUN_B when it holds several")
    args = ap.parse_args(argv)
    if args.rule not in RULES:
        print(f"compare_runs: --rule={args.rule!r} is not one of {list(RULES)}", file=sys.stderr)
        return 2
    try:
        a = load_pooled(args.run_a, args.policy_a)
        n = len([p for p in args.run_a.split(",") if p])
        lines = compare(a, load_pooled(args.run_b, args.policy_b, n), args.rule, args.by_skill)
    except (FileNotFoundError, ValueError) as e:
        print(f"compare_runs: {e}", file=sys.stderr)
        return 2
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
