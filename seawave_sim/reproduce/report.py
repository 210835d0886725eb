"""docs/RESULTS.md: the paper's two tables (clean and paper-rule success), the ablation effects with
their intervals, learning curves and the bar chart, from the reproduction's output folder."""

from __future__ import annotations

import json
import math
import platform
import time
from pathlib import Path

from seawave_sim.benchmark.protocol import PAPER_RM_EVAL, PAPER_ROBUSTNESS, wilson
from seawave_sim.reproduce.curves import parse_losses

LEVELS = ("level_1", "level_2", "level_3", "level_4")
ROBUST = ("seen", "unseen_background", "changing_lights", "distractors")
ROBUST_NAMES = {"seen": "Seen", "unseen_background": "Unseen backgrounds", "changing_lights": "Changing lights",
                "distractors": "Distractors"}
# RESULTS.md's command blocks are what the run did, not a test to run (tests/doc_blocks.py markers)
DOC_TEST_SKIP = ('<!-- test: skip="the reproduction itself: about 2 hours on 2 cores" '
                 'check=".venv/bin/python -m seawave_sim.reproduce.pipeline --help" -->')
RULES = {"success": "clean success (the target did what was asked and nothing else was disturbed)",
         "paper_success": "the paper's rule (the target condition of paper Table \"skills\" only)"}


def _records(results: dict, policy: str, task: str) -> list[dict]:
    eps = results["episodes"].get(policy, {})
    if task == "seen":
        return [r for t in ("level_2", "level_3", "level_4") for r in eps.get(t, [])]
    return eps.get(task, [])


def rate(records: list[dict], rule: str) -> tuple[int, int]:
    return sum(bool(r.get(rule, r["success"])) for r in records), len(records)


def cell(k: int, n: int) -> str:
    if not n:
        return "–"
    lo, hi = wilson(k, n)
    return f"{100 * k / n:.1f} [{100 * lo:.0f}, {100 * hi:.0f}]"


def newcombe(k1: int, n1: int, k2: int, n2: int) -> tuple[float, float, float]:
    """Difference p1 - p2 with Newcombe's hybrid-score 95% interval (two independent proportions)."""
    p1, p2 = k1 / n1, k2 / n2
    l1, u1 = wilson(k1, n1)
    l2, u2 = wilson(k2, n2)
    d = p1 - p2
    return d, d - math.sqrt((p1 - l1) ** 2 + (u2 - p2) ** 2), d + math.sqrt((u1 - p1) ** 2 + (p2 - l2) ** 2)


def level_table(results: dict, policies: list[str], rule: str) -> list[str]:
    lines = ["| Model | Level 1 | Level 2 | Level 3 | Level 4 | Mean |", "|---|---|---|---|---|---|"]
    for name, row in PAPER_RM_EVAL.items():
        lines.append(f"| {name} *(paper)* | " + " | ".join(f"{v:.2f}" for v in row) + " |")
    for p in policies:
        ks = [rate(_records(results, p, t), rule) for t in LEVELS]
        mean = sum(k / n for k, n in ks if n) / 4 if all(n for _, n in ks) else float("nan")
        lines.append(f"| {p} | " + " | ".join(cell(k, n) for k, n in ks) + f" | {100 * mean:.1f} |")
    return lines


def robust_table(results: dict, policies: list[str], rule: str) -> list[str]:
    lines = ["| Model | " + " | ".join(ROBUST_NAMES[c] for c in ROBUST) + " |", "|---|---|---|---|---|"]
    for name, row in PAPER_ROBUSTNESS.items():
        lines.append(f"| {name} *(paper)* | " + " | ".join(f"{v:.2f}" for v in row) + " |")
    for p in policies:
        lines.append(f"| {p} | " + " | ".join(cell(*rate(_records(results, p, c), rule)) for c in ROBUST) + " |")
    return lines


def skill_table(results: dict, policy: str) -> list[str]:
    skills = sorted({r["skill"] for t in LEVELS for r in _records(results, policy, t)})
    lines = ["| skill | " + " | ".join(f"L{t[-1]}" for t in LEVELS) + " |", "|---|" + "---|" * len(LEVELS)]
    for s in skills:
        row = []
        for t in LEVELS:
            rs = [r for r in _records(results, policy, t) if r["skill"] == s]
            k, n = rate(rs, "success")
            row.append(f"{k}/{n}" if n else "–")
        lines.append(f"| {s} | " + " | ".join(row) + " |")
    return lines


def _label_of(results: dict, path_fragment: str) -> str | None:
    for label, spec in results["protocol"]["policies"].items():
        if spec.rstrip("/").endswith(path_fragment):
            return label
    return None


def plot_losses(logs: dict[str, str], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    for i, (name, text) in enumerate(logs.items()):
        curves = parse_losses(text, keys=("loss_act", "loss_scene", "l1_loss"))
        if "loss_act" not in curves and "l1_loss" in curves:  # ACT logs its action loss as l1_loss
            s, v = zip(*curves["l1_loss"])
            axes[0].plot(s, v, label=f"{name} (L1, not MSE)", color=f"C{i}", linestyle="--")
        for ax, key in zip(axes, ("loss_act", "loss_scene")):
            if key in curves:
                s, v = zip(*curves[key])
                ax.plot(s, v, label=name, color=f"C{i}")  # one colour per model in both panels
    for ax, title in zip(axes, ("loss_act (action prediction)", "loss_scene (scene prediction)")):
        ax.set_title(title)
        ax.set_xlabel("training step")
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_success(curves: dict[str, dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.6))
    for name, res in curves.items():
        pts = []
        for label in res["protocol"]["policies"]:
            step = int(label.rsplit("@", 1)[-1]) if label.rsplit("@", 1)[-1].isdigit() else None
            recs = [r for t in LEVELS for r in res["episodes"][label].get(t, [])]
            if step is not None and recs:
                k, n = rate(recs, "success")
                lo, hi = wilson(k, n)
                pts.append((step, k / n, lo, hi))
        if pts:
            pts.sort()
            s, p, lo, hi = zip(*pts)
            ax.errorbar(s, [100 * x for x in p], yerr=[[100 * (a - b) for a, b in zip(p, lo)],
                                                        [100 * (b - a) for a, b in zip(p, hi)]],
                        marker="o", capsize=3, label=name)
    ax.set_xlabel("training step")
    ax.set_ylabel("clean success, levels 1-4 pooled (%)")
    ax.set_ylim(0, 100)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(cfg, walls: dict[str, float]) -> Path:
    out = cfg.out
    report = out / "report"
    figs = report / "results"
    figs.mkdir(parents=True, exist_ok=True)
    results = json.loads((out / "bench" / "all" / "results.json").read_text())
    labels = {m: _label_of(results, f"train/{m}") for m in cfg.models}
    builtins = [p for p in ("expert", "blind", "random") if p in results["episodes"]]
    policies = builtins + [labels[m] for m in cfg.models if labels[m]]
    logs = {m: (out / "logs" / f"train_{m}.log").read_text(encoding="utf-8", errors="replace")
            for m in cfg.models if (out / "logs" / f"train_{m}.log").exists()}
    plot_losses(logs, figs / "learning_curves.png")
    curves = {m: json.loads((out / "curves" / m / "results.json").read_text())
              for m in cfg.models if (out / "curves" / m / "results.json").exists()}
    if curves:
        plot_success(curves, figs / "success_vs_step.png")
    if (out / "bench" / "all" / "results.png").exists():
        (figs / "results.png").write_bytes((out / "bench" / "all" / "results.png").read_bytes())

    state = out / "state"
    stage_min = {p.stem: float(p.read_text()) / 60 for p in state.glob("*.done")}
    total_wall = walls.get("_total_s")
    protocol = ("the full protocol: 95 episodes per level and 120 per robustness scenario" if not cfg.eval_episodes
                else f"the first {cfg.eval_episodes} protocol episodes of every level and robustness scenario "
                     f"(the full protocol has 95 and 120)")
    recorded = "front and hand cameras" if cfg.wrist_camera else "front camera"
    cameras = (f"{recorded} recorded, {cfg.expert_orientation}-orientation expert; every model trains on "
               + ("a hand-camera-only copy" if cfg.cameras == "wrist" else "all recorded cameras"))
    lines = ["# SeaWave reproduction on a 2-core CPU", "",
             f"Produced by `make reproduce` ({time.strftime('%Y-%m-%d')}, {platform.machine()}, "
             f"{cfg.episodes} demonstrations of levels 1-4 at {cfg.image_size} px ({cameras}), {cfg.steps} "
             f"training steps at batch {cfg.batch_size} per Surfer model and {cfg.act_steps} for ACT (about the "
             f"same training time), {protocol}, for every policy). Every policy "
             f"meets the same episodes (protocol seed {results['protocol']['protocol_seed']}). "
             "Cells: success % [95% Wilson interval].", ""]
    if total_wall:
        lines += [f"Wall time here: {total_wall / 3600:.2f} h.", ""]
    lines += ["The paper's rows come from the paper's own simulator, objects, instructions and camera "
              "(a UE5 scene, 13K demonstrations, GPU training): they are shown for orientation and are "
              "not directly comparable with ours.", ""]
    for rule, what in RULES.items():
        lines += [f"## Four levels (paper Table RM_eval), {what}", "", *level_table(results, policies, rule), ""]
    for rule, what in RULES.items():
        lines += [f"## Robustness, levels 2-4 (paper Table robustness), {what}", "",
                  *robust_table(results, policies, rule), ""]
    main = labels.get("surfer")
    if main:
        ref = [r for t in LEVELS for r in _records(results, main, t)]
        lines += [f"## Does each part of Surfer help? (clean success, levels 1-4 pooled, {len(ref)} episodes each)", "",
                  "| comparison | difference (points) [95% Newcombe interval] |", "|---|---|"]
        for other in ("surfer_no_sp", "surfer_concat", "surfer_text_sp", "act", "blind"):
            lab = labels.get(other, other if other in builtins else None)
            if not lab:
                continue
            recs = [r for t in LEVELS for r in _records(results, lab, t)]
            d, lo, hi = newcombe(*rate(ref, "success"), *rate(recs, "success"))
            lines.append(f"| surfer − {other} | {100 * d:+.1f} [{100 * lo:+.1f}, {100 * hi:+.1f}] |")
        lines += ["", "An interval that contains 0 means this run cannot tell the two apart.", "",
                  f"## Surfer per skill (clean successes / episodes)", "", *skill_table(results, main), ""]
    lines += ["## Learning curves", "", "![losses](results/learning_curves.png)", ""]
    if curves:
        lines += [f"Success vs training step: the first {cfg.curve_episodes} protocol episodes of each level "
                  "for every saved checkpoint.", "", "![success vs step](results/success_vs_step.png)", ""]
    lines += ["## Bar chart", "", "![results](results/results.png)", "",
              "## How it was made", "", DOC_TEST_SKIP, "```bash", "make reproduce   # = the command below",
              f".venv/bin/python -m seawave_sim.reproduce.pipeline --output_dir={cfg.output_dir} "
              f"--episodes={cfg.episodes} --image_size={cfg.image_size} --steps={cfg.steps} "
              f"--act_steps={cfg.act_steps} --batch_size={cfg.batch_size} --checkpoints={cfg.checkpoints} "
              f"--curve_episodes={cfg.curve_episodes} --eval_episodes={cfg.eval_episodes} "
              f"--wrist_camera={str(cfg.wrist_camera).lower()} --cameras={cfg.cameras} "
              f"--expert_orientation={cfg.expert_orientation} --seed={cfg.seed} --publish_dir=docs", "```", "",
              "The stages it ran, with their wall times (their logs: `outputs/reproduce/logs/<stage>.log`):", "",
              DOC_TEST_SKIP, "```bash"]
    from seawave_sim.reproduce.pipeline import REPO, build_jobs

    for job in build_jobs(cfg):
        if job.command:
            took = f" ({stage_min[job.name]:.1f} min)" if job.name in stage_min else ""
            lines += [f"# {job.name}{took}", " ".join(job.command).replace(f"{REPO}/", "")]
    lines += ["```", ""]
    (report / "RESULTS.md").write_text("\n".join(lines), encoding="utf-8")
    summary = {p: {t: dict(zip(("clean", "paper", "n"), (*[rate(_records(results, p, t), r)[0] for r in RULES],
                                                          len(_records(results, p, t)))))
                   for t in (*LEVELS, *ROBUST)} for p in policies}
    (figs / "summary.json").write_text(json.dumps(summary, indent=1, sort_keys=True))
    return report / "RESULTS.md"
