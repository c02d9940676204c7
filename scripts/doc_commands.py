#!/usr/bin/env python3
"""Docs as tests: runs every shell command written in README.md and docs/*.md against a build.

What counts as a command, and what is checked (docs/doc_commands.md says the same for writers):

* Fenced code blocks tagged ``sh``, ``bash`` or ``shell``: every line (``\\`` continuations joined,
  blank and comment-only lines skipped) is one command. ``NAME=value`` lines are kept as variables for
  the later commands of the same document. A command runs with ``bash -c`` in a fresh workspace per
  document (a temporary folder holding copies of ``data/``, ``scripts/``, ``examples/``, ``docs/`` and
  README.md, ``build`` -> the build
  folder, the build's ``apps/`` first on PATH, so both ``swarmform`` and ``build/apps/swarmform``
  work), in document order. It must exit 0, and every ``--out X`` it names must exist afterwards.
  A line with a placeholder (see below) is a synopsis: checked, not run.
* What the checker needs goes in HTML comments right before the block (readers do not see them), one
  per line: ``<!-- check all: not run: REASON -->`` skips every command of the block,
  ``<!-- check N: not run: REASON -->`` the N-th command (1-based; blank and comment lines do not
  count), ``<!-- check N: exit K: REASON -->`` expects exit code K, ``<!-- check N: output: json -->``
  requires stdout to be one JSON document. A reason is required. Trailing ``#`` comments are for
  readers and are not read.
* Fenced blocks with any other tag (yaml, cpp, cmake, text, ...) are not commands. An untagged fence
  is an error: the writer has to say whether it is a command (sh) or not (text).
* Relative Markdown links must point to files that exist.
* Inline code spans that start with ``swarmform`` (or ``$B``, or a ``build/``, ``scripts/`` path or
  ``python3``) are commands too:
  - one that names only the program or a subcommand (``swarmform run``) is a reference, not run;
  - one with a placeholder (an upper-case word such as FILE, ``[...]``, ``<...>``, ``...``) is
    a synopsis: the program must exist and, for swarmform, every ``--option`` in it must be listed by
    ``swarmform SUBCOMMAND --help``;
  - any other one is run like a block command; ``<!-- not run: REASON -->`` right after the span
    skips it.

Usage: doc_commands.py --build BUILD_DIR [--source SRC] [--list] [--keep] [--timeout S] [FILE.md ...]
Exit 0 when every command passed (or was skipped with its reason), 1 otherwise, 2 on bad usage.
"""
import argparse
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

SHELL_TAGS = {"sh", "bash", "shell"}
PROGRAM_RE = re.compile(r"^(swarmform|\$B|build/|scripts/|python3 )")
PLACEHOLDER_RE = re.compile(r"\b[A-Z][A-Z0-9_]*[A-Z]\b|\[(?=[-A-Z.])|<[a-zA-Z]|\.\.\.")
ANNOT_SKIP_RE = re.compile(r"not run:\s*(.*\S)?")
ANNOT_EXIT_RE = re.compile(r"(?:^|\s)exit (\d+):\s*(.*\S)?")
ASSIGN_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*=\S*$")
INLINE_SKIP_RE = re.compile(r"^\s*<!--\s*not run:\s*(.*?)\s*-->")
DIRECTIVE_RE = re.compile(r"^\s*<!--\s*check\s+(all|\d+):\s*(.*?)\s*-->\s*$")


class Command:
    def __init__(self, doc, line, text, kind, comment=""):
        self.doc, self.line, self.text, self.kind = doc, line, text, kind  # kind: run | synopsis | ref
        self.comment = comment
        self.skip_reason = None
        self.expect = 0
        self.json = False  # "# output: json": stdout must be one JSON document
        self.error = None  # an annotation problem found while extracting

    def where(self):
        return f"{self.doc}:{self.line}"


def split_comment(line):
    """Splits a shell line into (command, comment) at the first unquoted '#' after whitespace."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1].isspace()):
            return line[:i].rstrip(), line[i + 1:].strip()
    return line.rstrip(), ""


def annotate(cmd):
    m = ANNOT_SKIP_RE.search(cmd.comment)
    if m:
        if not m.group(1):
            cmd.error = "'not run:' needs a reason"
        cmd.skip_reason = (m.group(1) or "").rstrip(")").strip() if "(not run:" in cmd.comment else (m.group(1) or "")
    if re.search(r"(?:^|\s)output: json\b", cmd.comment):
        cmd.json = True
    m = ANNOT_EXIT_RE.search(cmd.comment)
    if m:
        if not m.group(2):
            cmd.error = f"'exit {m.group(1)}:' needs a reason"
        cmd.expect = int(m.group(1))


def extract(path, display):
    """Returns (commands, errors) of one Markdown file."""
    commands, errors = [], []
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    fence = None  # (marker, tag, start line)
    pending = None  # (start line, text) of a continued shell line
    directives = []  # (line, target, text) of the <!-- check ... --> lines right before a fence
    block_cmds = []  # the commands of the current shell block, for its directives
    for number, raw in enumerate(lines, 1):
        stripped = raw.strip()
        m = re.match(r"^(\s*)(`{3,}|~{3,})\s*([^\s`]*)", raw)
        if fence is None and m:
            tag = m.group(3).lower()
            fence = (m.group(2), tag, number)
            block_cmds = []
            if not tag:
                errors.append(f"{display}:{number}: untagged code block (tag it sh to run it as commands, "
                              f"text or the language otherwise)")
            if directives and tag not in SHELL_TAGS:
                errors.append(f"{display}:{directives[0][0]}: a check directive before a block that is not sh")
                directives = []
            continue
        if fence is None:
            d = DIRECTIVE_RE.match(raw)
            if d:
                directives.append((number, d.group(1), d.group(2)))
                continue
            if directives and stripped:
                errors.append(f"{display}:{directives[0][0]}: a check directive must come right before its sh block")
                directives = []
        if fence is not None:
            if stripped.startswith(fence[0]) and stripped.strip(fence[0][0]) == "":
                if pending:
                    errors.append(f"{display}:{pending[0]}: the block ends inside a continued line")
                    pending = None
                directed = {}  # command -> the line of the directive that names it
                for line_no, target, text in directives:
                    targets = block_cmds if target == "all" else block_cmds[max(0, int(target) - 1):int(target)]
                    if not targets:
                        errors.append(f"{display}:{line_no}: 'check {target}' but the block has "
                                      f"{len(block_cmds)} commands")
                    if target != "all" and targets and targets[0].kind == "assign":
                        errors.append(f"{display}:{line_no}: 'check {target}' names the assignment "
                                      f"'{targets[0].text}', which always runs (expected the number of a command)")
                        continue
                    for cmd in targets:
                        if id(cmd) in directed:
                            errors.append(f"{display}:{line_no}: a second directive for the command of line "
                                          f"{cmd.line} (the first is on line {directed[id(cmd)]}; one per command)")
                        directed[id(cmd)] = line_no
                        cmd.comment = text
                        annotate(cmd)
                        if not (cmd.skip_reason or cmd.expect or cmd.json) and not cmd.error:
                            cmd.error = (f"'check {target}: {text}' is not a directive (expected 'not run: REASON', "
                                         f"'exit N: REASON' or 'output: json')")
                directives = []
                fence = None
                continue
            if fence[1] in SHELL_TAGS:
                text = raw.strip()
                if pending:
                    start, text = pending[0], pending[1] + " " + text
                else:
                    start = number
                if text.endswith("\\"):
                    pending = (start, text[:-1].rstrip())
                    continue
                pending = None
                cmd_text, comment = split_comment(text)
                if not cmd_text:
                    continue
                if ASSIGN_RE.match(cmd_text):
                    kind = "assign"
                elif PLACEHOLDER_RE.search(cmd_text):
                    kind = "synopsis"  # cannot be pasted as written; its options are checked instead
                else:
                    kind = "run"
                cmd = Command(display, start, cmd_text, kind)  # the trailing comment is the reader's
                commands.append(cmd)
                block_cmds.append(cmd)
            continue
        # Prose: links to files of the repository must resolve (the docs stand on their own).
        for link in re.finditer(r"\]\(([^)\s]+)\)", raw):
            target = link.group(1).split("#", 1)[0]
            if not target or re.match(r"^[a-z]+:", target):
                continue
            if not os.path.exists(os.path.join(os.path.dirname(path), target)):
                errors.append(f"{display}:{number}: link to {link.group(1)}, which does not exist")
        # Prose: inline code spans.
        for span in re.finditer(r"(?<!`)`([^`\n]+)`(?!`)", raw):
            text = span.group(1).strip()
            if not PROGRAM_RE.match(text):
                continue
            words = text.split()
            if words[0] == "python3":
                is_ref = False
            elif words[0] in ("swarmform", "$B"):
                is_ref = len(words) == 1 or (len(words) == 2 and re.fullmatch(r"[a-z]+", words[1]) is not None)
            else:
                is_ref = len(words) == 1
            if text.endswith(".py") and len(words) == 1:
                is_ref = True
            if is_ref:
                kind = "ref"
            elif PLACEHOLDER_RE.search(text):
                kind = "synopsis"
            else:
                kind = "run"
            cmd = Command(display, number, text, kind)
            skip = INLINE_SKIP_RE.match(raw[span.end():])
            if skip:
                cmd.skip_reason = skip.group(1)
                if not cmd.skip_reason:
                    cmd.error = "'not run:' needs a reason"
            commands.append(cmd)
    if fence is not None:
        errors.append(f"{display}:{fence[2]}: code block never closed")
    if directives:
        errors.append(f"{display}:{directives[0][0]}: a check directive must come right before its sh block")
    return commands, errors


def make_workspace(source, build):
    ws = tempfile.mkdtemp(prefix="swarmform_docs_")
    for folder in ("data", "scripts", "examples", "docs"):
        if os.path.isdir(os.path.join(source, folder)):
            shutil.copytree(os.path.join(source, folder), os.path.join(ws, folder), symlinks=True)
    if os.path.exists(os.path.join(source, "README.md")):
        shutil.copy(os.path.join(source, "README.md"), ws)
    os.symlink(os.path.abspath(build), os.path.join(ws, "build"))
    return ws


def environment(build):
    env = dict(os.environ)
    env["PATH"] = os.path.join(os.path.abspath(build), "apps") + os.pathsep + env.get("PATH", "")
    env.pop("B", None)
    return env


def expand_program(text, variables):
    """The program word of a command, with $B-style variables replaced."""
    words = shlex.split(text, comments=True)
    if not words:
        return "", []
    for i, w in enumerate(words):
        for name, value in variables.items():
            w = w.replace("$" + name, value)
        words[i] = w
    return words[0], words


def out_targets(words):
    targets = []
    for i, w in enumerate(words):
        if w == "--out" and i + 1 < len(words):
            targets.append(words[i + 1])
        elif w.startswith("--out="):
            targets.append(w[len("--out="):])
    return targets


def help_options(ws, env, program_words, cache):
    key = tuple(program_words)
    if key not in cache:
        p = subprocess.run(list(program_words) + ["--help"], cwd=ws, env=env, capture_output=True, text=True,
                           timeout=60)
        cache[key] = (p.returncode, set(re.findall(r"--[a-z][a-z0-9-]*", p.stdout)))
    return cache[key]


def check_synopsis(cmd, ws, env, variables, cache):
    text = cmd.text
    for name, value in variables.items():
        text = text.replace("$" + name, value)
    words = text.split()
    program = words[0]
    if program == "python3":
        program = words[1] if len(words) > 1 else ""
    if "/" in program and not os.path.exists(os.path.join(ws, program)):
        return f"{program} does not exist"
    if os.path.basename(program) != "swarmform":
        return None
    exe = shutil.which("swarmform", path=env["PATH"]) if "/" not in program else os.path.join(ws, program)
    if exe is None:
        return "swarmform is not on PATH"
    sub = []
    for w in words[1:]:
        if re.fullmatch(r"[a-z]+", w):
            sub.append(w)
        else:
            break
    rc, options = help_options(ws, env, [exe] + sub, cache)
    if rc != 0:
        return f"'{' '.join(['swarmform'] + sub)} --help' exits {rc}: no such subcommand"
    unknown = [o for o in re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", text) if o not in options]
    if unknown:
        return f"'{' '.join(['swarmform'] + sub)} --help' lists no {', '.join(unknown)}"
    return None


def run_command(cmd, ws, env, variables, timeout, log_dir, index):
    prelude = "".join(f"{k}={shlex.quote(v)}\n" for k, v in variables.items())
    script = "set -o pipefail\n" + prelude + cmd.text + "\n"
    out_path = os.path.join(log_dir, f"{index:03d}.out")
    err_path = os.path.join(log_dir, f"{index:03d}.err")
    start = time.monotonic()
    with open(out_path, "w") as out, open(err_path, "w") as err:
        try:
            p = subprocess.run(["bash", "-c", script], cwd=ws, env=env, stdout=out, stderr=err, timeout=timeout)
            rc = p.returncode
        except subprocess.TimeoutExpired:
            rc = None
    elapsed = time.monotonic() - start
    with open(err_path) as f:
        err_tail = f.read().strip().splitlines()[-3:]
    if rc is None:
        return f"timed out after {timeout} s", elapsed, err_tail
    if rc != cmd.expect:
        return f"exit {rc}, expected {cmd.expect}", elapsed, err_tail
    _, words = expand_program(cmd.text, variables)
    missing = [t for t in out_targets(words) if not os.path.exists(os.path.join(ws, t))]
    if missing:
        return f"--out {missing[0]} was not written", elapsed, err_tail
    if cmd.json:
        try:
            with open(out_path) as f:
                json.load(f)
        except ValueError as e:
            return f"stdout is not JSON ({e})", elapsed, err_tail
    return None, elapsed, err_tail


def default_files(source):
    files = [os.path.join(source, "README.md")]
    docs = os.path.join(source, "docs")
    if os.path.isdir(docs):
        files += sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    return [f for f in files if os.path.exists(f)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="*", help="Markdown files (default: README.md and docs/*.md of --source)")
    ap.add_argument("--source", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
                    help="source tree (data/ and scripts/ are copied from it)")
    ap.add_argument("--build", help="build folder (holds apps/swarmform)")
    ap.add_argument("--list", action="store_true", help="print the commands found, run nothing")
    ap.add_argument("--keep", action="store_true", help="keep the workspaces")
    ap.add_argument("--timeout", type=float, default=300, help="seconds per command (default 300)")
    args = ap.parse_args()
    source = os.path.abspath(args.source)
    files = args.files or default_files(source)

    all_errors, per_doc = [], []
    for path in files:
        display = os.path.relpath(os.path.abspath(path), source)
        if display.startswith(".."):
            display = path
        commands, errors = extract(path, display)
        all_errors += errors
        all_errors += [f"{c.where()}: {c.error}: {c.text}" for c in commands if c.error]
        per_doc.append((display, commands))

    if args.list:
        for display, commands in per_doc:
            for c in commands:
                state = f"not run: {c.skip_reason}" if c.skip_reason is not None else c.kind
                if c.expect:
                    state += f", exit {c.expect}"
                print(f"{c.where()}: [{state}] {c.text}")
        for e in all_errors:
            print(f"ERROR {e}")
        return 1 if all_errors else 0

    if not args.build:
        ap.error("--build is required unless --list")
    build = os.path.abspath(args.build)
    env = environment(build)
    failures = list(all_errors)
    counts = {"ran": 0, "synopsis": 0, "skipped": 0, "ref": 0}
    total_start = time.monotonic()
    for display, commands in per_doc:
        if not any(c.kind in ("run", "synopsis") for c in commands):
            continue
        ws = make_workspace(source, build)
        log_dir = os.path.join(ws, ".doc_logs")
        os.makedirs(log_dir)
        variables, help_cache = {}, {}
        for index, c in enumerate(commands):
            if c.kind == "assign":
                name, value = c.text.split("=", 1)
                variables[name] = value
                continue
            if c.kind == "ref":
                counts["ref"] += 1
                continue
            if c.skip_reason is not None:
                counts["skipped"] += 1
                print(f"SKIP {c.where()}: {c.text}  (not run: {c.skip_reason})")
                continue
            if c.kind == "synopsis":
                counts["synopsis"] += 1
                problem = check_synopsis(c, ws, env, variables, help_cache)
                if problem:
                    failures.append(f"{c.where()}: synopsis `{c.text}`: {problem}")
                    print(f"FAIL {c.where()}: synopsis {c.text}: {problem}")
                else:
                    print(f"ok   {c.where()}: synopsis {c.text}")
                continue
            counts["ran"] += 1
            problem, elapsed, err_tail = run_command(c, ws, env, variables, args.timeout, log_dir, index)
            if problem:
                detail = ("; stderr: " + " | ".join(err_tail)) if err_tail else ""
                failures.append(f"{c.where()}: `{c.text}`: {problem}{detail}")
                print(f"FAIL {c.where()}: {c.text}  ({problem}, {elapsed:.1f} s){detail}")
            else:
                print(f"ok   {c.where()}: {c.text}  ({elapsed:.1f} s)")
            sys.stdout.flush()
        if args.keep:
            print(f"workspace of {display}: {ws}")
        else:
            shutil.rmtree(ws, ignore_errors=True)
    print(f"\n{counts['ran']} commands run, {counts['synopsis']} synopses checked, {counts['skipped']} not run "
          f"(reasons above), {counts['ref']} references; {time.monotonic() - total_start:.1f} s")
    if failures:
        print(f"\n{len(failures)} problem(s):")
        for f in failures:
            print(f"  {f}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
