"""README.md and the docs as executable documentation (marker convention: tests/doc_blocks.py).

Every shell and Python block of README.md, BENCHMARKS.md and docs/*.md runs, in document order, in
one temp folder holding a copy of the repository, from a fresh `bash --noprofile --norc` with
.venv/bin first on PATH; size overrides come from `<!-- test: ... -->` markers. Inline commands
(`seawave-...`, `python -m seawave_sim...`, `make ...`) are checked with --help. New blocks are
picked up automatically; one that breaks, needs a placeholder filled in or runs too long fails
here, naming its file and line.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from doc_blocks import (PYTHON, SHELL, Block, Command, MarkerError, Outcome, check_file, commands, extract,
                        move_roots, parse_marker, placeholders, prepare, run_script)
from markdown_it import MarkdownIt

REPO = Path(__file__).resolve().parents[1]
VENV = Path(sys.prefix)
PASS_ENV = ("HF_HUB_OFFLINE", "OMP_NUM_THREADS", "TOKENIZERS_PARALLELISM")
WRAPPERS = ("taskset", "nice", "timeout", "env", "time")
LLM_REPLY = "\n".join(["Could you lift the mug off the table?", "Please pick up the apple.",
                       "Knock the bottle over, please."])


def doc_files() -> list[Path]:
    return [p for p in [REPO / "README.md", REPO / "BENCHMARKS.md", *sorted((REPO / "docs").rglob("*.md"))]
            if p.is_file()]


def all_blocks() -> list[Block]:
    return [b for p in doc_files() for b in extract(p, REPO)]


def repo_files() -> list[str]:
    """The working tree as a checkout would have it: tracked plus new, not ignored, files."""
    try:
        out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                             cwd=REPO, capture_output=True, check=True, timeout=60).stdout
        return [f for f in out.decode().split("\0") if f and (REPO / f).is_file()]
    except (OSError, subprocess.CalledProcessError):  # no git: everything but outputs and caches
        skip = {".venv", ".git", "outputs", "__pycache__", ".pytest_cache"}
        return [str(p.relative_to(REPO)) for p in REPO.rglob("*")
                if p.is_file() and not skip & set(p.relative_to(REPO).parts)]


def make_workdir(base: Path) -> Path:
    work = base / "checkout"
    for f in repo_files():
        (work / f).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / f, work / f)
    (work / ".venv").symlink_to(VENV)
    for d in ("tmp", "data", ".doctest"):
        (work / d).mkdir(exist_ok=True)
    return work


def fresh_env(work: Path, llm_url: str = "") -> dict:
    env = {"PATH": f"{work}/.venv/bin:/usr/local/bin:/usr/bin:/bin", "HOME": os.environ.get("HOME", str(work)),
           "LANG": "C.UTF-8", "TERM": "dumb", "TMPDIR": str(work / "tmp"),
           "HF_LEROBOT_HOME": str(work / "hf_lerobot"), "DOCTEST_LLM_URL": llm_url}
    env.update({k: os.environ[k] for k in PASS_ENV if k in os.environ})
    return env


# -- --help checks ---------------------------------------------------------------------------

def help_argv(words: list[str]) -> list[str] | None:
    """The command that checks a not-run command: `<program> --help`, `make -n <targets>`."""
    words = list(words)
    while words and re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", words[0]):  # VAR=value prefixes
        words.pop(0)
    while words and words[0] in WRAPPERS:  # taskset -c 0 / nice -n 5 / timeout 60 / env / time
        w = words.pop(0)
        if w in ("taskset", "nice") and words and words[0].startswith("-"):
            words = words[2:]
        elif w in ("taskset", "timeout"):
            words = words[1:]
        while w == "env" and words and "=" in words[0]:
            words.pop(0)
    if not words:
        return None
    prog = words[0]
    if prog == "make":
        return ["make", "-n", *[w for w in words[1:] if not w.startswith("-")]]
    if prog.endswith(".sh"):
        return ["bash", "-n", prog]
    if prog.rsplit("/", 1)[-1].startswith("python"):
        if len(words) > 2 and words[1] == "-m":
            return [prog, "-m", words[2], "--help"]
        if len(words) > 1 and words[1].endswith(".py"):
            return [prog, words[1], "--help"]
        return None
    return [prog, "--help"]


# one answer per argv for the whole process: the doc-block and inline tests ask many of the same
# programs (lerobot-train's --help alone takes 7 s), and share an xdist worker (HELP_GROUP)
HELP_CACHE: dict[tuple, tuple[str, str]] = {}
HELP_GROUP = pytest.mark.xdist_group("readme_help")  # needs `--dist loadgroup` (the Makefile's)


class HelpChecker:
    def __init__(self, work: Path, env: dict):
        self.work, self.env, self.cache = work, env, HELP_CACHE

    def __call__(self, words: list[str], where: str) -> tuple[str, str]:
        """('' or why it failed, the help text)."""
        argv = help_argv(words)
        if argv is None:
            return "", ""
        key = tuple(argv)
        if key not in self.cache:
            try:
                p = subprocess.run(argv, cwd=self.work, env=self.env, capture_output=True, text=True, timeout=120,
                                   stdin=subprocess.DEVNULL)
                text = p.stdout + p.stderr
                bad = p.returncode != 0 or (argv[-1] == "--help" and not p.stdout.strip())
                why = f"`{' '.join(argv)}` exited {p.returncode}{' and printed nothing' if not p.stdout.strip() else ''}"
                self.cache[key] = (why if bad else "", text)
            except (OSError, subprocess.TimeoutExpired) as e:
                self.cache[key] = (f"`{' '.join(argv)}` failed: {e}", "")
        why, text = self.cache[key]
        return (f"{where}: {why}\n{text[-1500:]}" if why else ""), text


# -- the blocks ------------------------------------------------------------------------------

def run_block(b: Block, work: Path, env: dict, check_help: HelpChecker) -> Outcome | None:
    """None for blocks that are data without a file= marker (json examples, bibtex, ...)."""
    m = b.marker
    if m.file:
        path = work / m.file
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(b.text, encoding="utf-8")
        why = check_file(b, path)
        return Outcome(not why, 0.0, "", why)
    if b.lang not in (SHELL, PYTHON):
        return None
    prep = prepare(b, work)
    stem = re.sub(r"\W", "_", b.where)
    script = work / ".doctest" / (stem + (".sh" if b.lang == SHELL else ".py"))
    if b.lang == SHELL:
        script.write_text("set -eo pipefail\n" + prep.script, encoding="utf-8")
        syntax = subprocess.run(["bash", "-n", str(script)], capture_output=True, text=True)
        if syntax.returncode:
            return Outcome(False, 0.0, syntax.stderr, "not valid bash")
        running = [c for c in commands(prep.script) if c.text != ":"]
    else:
        script.write_text(prep.script, encoding="utf-8")
        try:
            compile(prep.script, str(script), "exec")
        except SyntaxError as e:
            return Outcome(False, 0.0, str(e), "not valid Python")
        running = [] if m.skip is not None else [Command(0, 0, prep.script)]
    if m.skip is None:
        holes = [h for c in running for h in placeholders(_code_only(c.text, b.lang))]
        if holes:
            return Outcome(False, 0.0, "", f"placeholder(s) {holes} in a command that runs: fill them in the "
                                             "doc, or mark the block (sub=, skip_line= with reason=, skip=)")
    problems = [check_help(c.words, b.where)[0] for c in prep.skipped]
    if m.skip is not None:
        if m.check:
            out = run_script(["bash", "--noprofile", "--norc", "-eo", "pipefail", "-c", move_roots(m.check, work)],
                             work, env, m.timeout, script.with_suffix(".check.log"))
            problems.append(f"{b.where}: check `{m.check}`: {out.why}\n{out.output[-1500:]}" if not out.ok else "")
        problems = [p for p in problems if p]
        return Outcome(not problems, 0.0, "\n".join(problems), "skipped, but its checks failed" if problems else "")
    argv = ["bash", "--noprofile", "--norc", str(script)] if b.lang == SHELL else [str(work / ".venv/bin/python"), str(script)]
    out = run_script(argv, work, env, m.timeout, script.with_suffix(".log"))
    problems = [p for p in problems if p]
    if problems:
        return Outcome(False, out.seconds, out.output + "\n".join(problems), out.why or "a skip_line command's check failed")
    return out


def _code_only(text: str, lang: str) -> str:
    if lang == PYTHON:
        return "\n".join(line.split("#", 1)[0] for line in text.splitlines())
    return text


def test_markers_parse_and_every_block_is_found():
    blocks = all_blocks()
    where = {b.doc for b in blocks}
    assert {"README.md", "docs/baselines.md"} <= where
    readme = [b for b in blocks if b.doc == "README.md"]
    assert sum(b.lang == SHELL for b in readme) >= 6 and sum(b.lang == PYTHON for b in readme) >= 1
    jsonl = [b for b in readme if b.marker.file and b.marker.file.endswith(".jsonl")]
    assert jsonl, "the episode-spec example is written to a file and checked"


def test_marker_grammar_and_command_scanner(tmp_path):
    m = parse_marker('args.seawave-generate="--num_episodes=1" args.seawave-generate=--seed=3 sub="a b=>c" timeout=9')
    assert m.args == {"seawave-generate": "--num_episodes=1 --seed=3"} and m.subs == [("a b", "c")] and m.timeout == 9
    for bad in ("bogus=1", "skip=", "skip_line=x", "sub=nothing", "noequals"):
        with pytest.raises(MarkerError):
            parse_marker(bad)
    script = ("make demo   # the main job\nFOO=1 seawave-generate --a='x # y' \\\n    --b=2  # end\n"
              "echo 'ok' && .venv/bin/seawave-benchmark --c=\"q;r\"\n")
    cmds = commands(script)
    assert [c.program for c in cmds] == ["make", "seawave-generate", "echo", ".venv/bin/seawave-benchmark"]
    assert cmds[1].words[-1] == "--b=2" and cmds[3].has_word("seawave-benchmark")
    md = tmp_path / "doc.md"
    md.write_text("<!-- test: args.seawave-benchmark=--n=1 args.make=-n sub=/data/x=>/data/y -->\n```bash\n"
                  + script.replace("--b=2", "--b=2 /data/x") + "```\n\n```json\n{}\n```\n", encoding="utf-8")
    (block, data) = extract(md, tmp_path)
    assert block.line == 2 and data.lang == "json"
    prep = prepare(block, tmp_path / "w")
    assert "make demo -n   # the main job" in prep.script and '--c="q;r" --n=1\n' in prep.script
    assert f"{tmp_path}/w/data/y" in prep.script and "--b=2" in prep.script
    block.marker = parse_marker("args.nothere=1")
    with pytest.raises(MarkerError, match="matches no command"):
        prepare(block, tmp_path)
    assert placeholders("lerobot-train --dataset.repo_id=<user>/<name> --n=...") == ["<user>", "<name>", "..."]
    assert not placeholders("ls ../x a...b 'x' 2>&1")
    assert help_argv(["MUJOCO_GL=egl", "taskset", "-c", "0", ".venv/bin/python", "b/x.py", "--r", "5"]) == \
        [".venv/bin/python", "b/x.py", "--help"]
    assert help_argv(["make", "demo"]) == ["make", "-n", "demo"]


@HELP_GROUP
def test_doc_blocks_run(tmp_path):
    """Every block, in order, sharing one folder: the README's own chain (generate -> replay /
    viz -> train -> evaluate) included. Fails listing every broken block."""
    from test_instructions_llm import Server  # the same tiny OpenAI-compatible endpoint

    blocks = all_blocks()
    work = make_workdir(tmp_path)
    server = Server([(200, LLM_REPLY)])
    failures, timings = [], []
    try:
        env = fresh_env(work, server.url)
        check_help = HelpChecker(work, env)
        for b in blocks:
            try:
                out = run_block(b, work, env, check_help)
            except MarkerError as e:
                out = Outcome(False, 0.0, "", str(e))
            if out is None:
                continue
            timings.append(f"{out.seconds:6.1f} s  {b.where}")
            if not out.ok:
                failures.append(f"--- {b.where} ({b.lang}): {out.why}\n{b.text.strip()[:600]}\n... output:\n"
                                f"{out.output[-2500:]}")
    finally:
        server.close()
    print("\n".join(timings))
    assert not failures, f"{len(failures)} doc block(s) failed:\n" + "\n".join(failures)


# -- inline commands -------------------------------------------------------------------------

def inline_commands() -> list[tuple[str, str]]:
    """(where, text) of inline code spans that are commands of this project."""
    out = []
    for path in doc_files():
        doc = str(path.relative_to(REPO))
        for tok in MarkdownIt("commonmark").parse(path.read_text(encoding="utf-8")):
            for child in tok.children or ():
                if child.type == "code_inline" and _is_ours(child.content):
                    out.append((f"{doc}:{tok.map[0] + 1}", child.content))
    return out


def _is_ours(text: str) -> bool:
    argv = help_argv(Command(0, 0, text).words)
    if not argv:
        return False
    prog = argv[0].rsplit("/", 1)[-1]
    if argv[0] == "make":
        return len(argv) > 2
    if prog.startswith("python"):
        return argv[1] != "-m" or argv[2].startswith("seawave_sim")
    return prog.startswith(("seawave-", "lerobot-"))


@HELP_GROUP
def test_inline_commands_answer_help(tmp_path):
    found = inline_commands()
    assert any("seawave-contact-sheet" in t for _, t in found)
    work = make_workdir(tmp_path)
    check_help = HelpChecker(work, fresh_env(work))
    failures = []
    for where, text in found:
        words = Command(0, 0, text).words
        why, help_text = check_help(words, where)
        if why:
            failures.append(why)
            continue
        ours = not help_argv(words)[0].rsplit("/", 1)[-1].startswith("lerobot-")  # LeRobot's helps omit plugin flags
        for flag in re.findall(r"(?<!\S)(--[\w.-]+)", text) if ours else ():
            if flag != "--help" and not re.search(rf"{re.escape(flag)}(?![\w.-])", help_text):
                failures.append(f"{where}: `{text}` uses {flag}, which `{' '.join(help_argv(words))}` does not list")
    assert not failures, "\n".join(failures)
