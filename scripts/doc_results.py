#!/usr/bin/env python3
"""Writes and checks the results quoted in README.md and docs/: every measured number there comes from here.

A results block is Markdown between two HTML comments (invisible when rendered):

    <!-- results: ID -->
    ... text written by the generator ID ...
    <!-- /results: ID -->

(on one line, the same markers wrap a value inside a sentence). The generators live in
scripts/doc_results/*.py, one module per topic; each module has a dict ``BLOCKS = {ID: function}``, and a
function takes the run context (``Context`` below: runs, benches and commands against a build, cached,
in parallel) and returns the block's text. A module may list ids in ``TIMINGS``: numbers that depend on
the machine. Those are written only with ``--timings`` and never compared; their text must say
"measured on" and name the machine. ``IMAGES = {path: function(ctx, dest)}`` regenerates a figure or
screenshot the docs show; ``--check`` compares pixels (through ffmpeg) with a tolerance for screenshots.

  doc_results.py --build BUILD --write [--timings] [--only ID,...]   regenerate the blocks in place
  doc_results.py --build BUILD --check [--only ID,...]               exit 1 naming file:line per stale block
  doc_results.py --list                                              the blocks, where they are, what runs
  --set KEY=VALUE (repeatable) is added to every `swarmform run`: it acts as a changed default, which is
  how the checker's own test shows that a default change fails the check.

Exit 0 when every block matches (or was written), 1 when one is stale, 2 on bad usage or a failed run.
"""
import argparse
import concurrent.futures
import csv
import difflib
import glob
import hashlib
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
GENERATORS = os.path.join(SOURCE, "scripts", "doc_results")
OPEN_RE = re.compile(r"<!-- results: ([A-Za-z0-9_.\-]+) -->")
CLOSE_FMT = "<!-- /results: {} -->"


class UsageError(Exception):
    pass


class Run:
    """One `swarmform run`: summary.json as a dict, metrics.csv as a list of dicts of floats."""

    def __init__(self, out):
        self.out = out
        with open(os.path.join(out, "summary.json")) as f:
            self.summary = json.load(f)
        with open(os.path.join(out, "metrics.csv")) as f:
            self.metrics = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]

    def first_time(self, key, level):
        """The first recorded time at which metrics.csv's `key` reaches `level`, or None."""
        for r in self.metrics:
            if r[key] >= level:
                return r["t"]
        return None

    def at_time(self, key, t):
        """`key` in the last recorded row at or before time t."""
        best = None
        for r in self.metrics:
            if r["t"] <= t + 1e-9:
                best = r[key]
        return best


class Context:
    """What generators use: cached runs, benches and commands against one build."""

    def __init__(self, build, jobs, extra_sets):
        self.build = os.path.abspath(build)
        self.exe = os.path.join(self.build, "apps", "swarmform")
        self.jobs = jobs
        self.extra_sets = list(extra_sets)
        self.tmp = tempfile.mkdtemp(prefix="doc_results_")
        self._cache = {}
        self._lock = threading.Lock()
        # Fan-out uses plain threads (waiting on each other never deadlocks); the semaphore bounds the
        # processes that run at once.
        self._slots = threading.BoundedSemaphore(jobs)

    def close(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def _folder(self, key):
        return os.path.join(self.tmp, hashlib.sha1(repr(key).encode()).hexdigest()[:16])

    def _once(self, key, make):
        with self._lock:
            fut = self._cache.get(key)
            if fut is None:
                fut = self._cache[key] = concurrent.futures.Future()
                owner = True
            else:
                owner = False
        if owner:
            try:
                fut.set_result(make())
            except BaseException as e:  # noqa: B902 - handed to every waiter
                fut.set_exception(e)
        return fut.result()

    def command(self, args, ok=(0,)):
        """Runs swarmform (args without the program) from the source folder; returns (exit, stdout)."""
        key = ("cmd", tuple(args))

        def make():
            with self._slots:
                p = subprocess.run([self.exe] + list(args), cwd=SOURCE, capture_output=True, text=True)
            if p.returncode not in ok:
                raise UsageError(f"swarmform {' '.join(args)}: exit {p.returncode}: {p.stderr.strip()[:300]}")
            return p.returncode, p.stdout
        return self._once(key, make)

    def run(self, scenario, seed=1, args=()):
        """`swarmform run SCENARIO --seed S ARGS --no-figures --no-replay` (exit 0 or 1), cached."""
        args = tuple(args)
        key = ("run", scenario, seed, args, tuple(self.extra_sets))

        def make():
            out = self._folder(key)
            cmd = ["run", scenario, "--seed", str(seed), "--out", out, "--no-figures", "--no-replay", "--quiet"]
            cmd += list(args)
            for kv in self.extra_sets:
                cmd += ["--set", kv]
            with self._slots:
                p = subprocess.run([self.exe] + cmd, cwd=SOURCE, capture_output=True, text=True)
            if p.returncode not in (0, 1):  # 1: the run missed its success rule, still a result
                raise UsageError(f"swarmform {' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()[:300]}")
            return Run(out)
        return self._once(key, make)

    def runs(self, scenario, seeds, args=()):
        """The runs of several seeds, in parallel; a list in seed order."""
        return self.parallel(lambda s: self.run(scenario, s, args), seeds)

    def bench(self, config=None, args=()):
        """`swarmform bench [CONFIG] ARGS --out DIR` (plots off), cached; returns the folder."""
        args = tuple(args)
        key = ("bench", config, args)

        def make():
            out = self._folder(key)
            cmd = ["bench"] + ([config] if config else []) + list(args) + ["--out", out, "--jobs", str(self.jobs),
                                                                         "--quiet", "--no-plots"]
            with self._slots:
                p = subprocess.run([self.exe] + cmd, cwd=SOURCE, capture_output=True, text=True)
            if p.returncode != 0:
                raise UsageError(f"swarmform {' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()[:300]}")
            return out
        return self._once(key, make)

    def bench_rows(self, config=None, args=()):
        """runs.csv of a bench as a list of dicts (strings)."""
        with open(os.path.join(self.bench(config, args), "runs.csv")) as f:
            return list(csv.DictReader(f))

    def script(self, args):
        """Runs a project script (python3 scripts/X.py ...) from the source folder; returns stdout."""
        key = ("script", tuple(args), tuple(self.extra_sets))

        def make():
            with self._slots:
                p = subprocess.run([sys.executable] + list(args), cwd=SOURCE, capture_output=True, text=True,
                                   env=dict(os.environ, SWARMFORM_EXE=self.exe))
            if p.returncode not in (0, 1):
                raise UsageError(f"{' '.join(args)}: exit {p.returncode}: {p.stderr.strip()[:300]}")
            return p.stdout
        return self._once(key, make)

    def parallel(self, fn, items):
        """fn over items on the context's pool, results in order."""
        results = [None] * len(items)
        errors = []

        def work(k, item):
            try:
                results[k] = fn(item)
            except BaseException as e:  # noqa: B902 - re-raised in the caller
                errors.append(e)
        threads = [threading.Thread(target=work, args=(k, item)) for k, item in enumerate(items)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        if errors:
            raise errors[0]
        return results


def load_generators():
    blocks, timings, images, origin = {}, set(), {}, {}
    for path in sorted(glob.glob(os.path.join(GENERATORS, "*.py"))):
        name = os.path.splitext(os.path.basename(path))[0]
        if name.startswith("_"):
            continue
        spec = importlib.util.spec_from_file_location("doc_results_" + name, path)
        mod = importlib.util.module_from_spec(spec)
        sys.path.insert(0, GENERATORS)
        try:
            spec.loader.exec_module(mod)
        finally:
            sys.path.pop(0)
        for bid, fn in getattr(mod, "BLOCKS", {}).items():
            if bid in blocks:
                raise UsageError(f"{path}: block id '{bid}' is also defined in {origin[bid]}")
            blocks[bid], origin[bid] = fn, path
        timings |= set(getattr(mod, "TIMINGS", ()))
        for img, fn in getattr(mod, "IMAGES", {}).items():
            images[img] = fn
    return blocks, timings, images


def doc_files():
    files = [os.path.join(SOURCE, "README.md")]
    for root, dirs, names in os.walk(os.path.join(SOURCE, "docs")):
        dirs.sort()
        files += [os.path.join(root, n) for n in sorted(names) if n.endswith(".md")]
    return files


class Block:
    def __init__(self, path, line, bid, start, end, inline):
        self.path, self.line, self.id = path, line, bid
        self.start, self.end = start, end  # character offsets of the content inside the markers
        self.inline = inline

    def where(self):
        return f"{os.path.relpath(self.path, SOURCE)}:{self.line}"


def fenced_ranges(text):
    """(start, end) character offsets of the fenced code blocks: markers shown inside them are examples."""
    ranges, start, marker, pos = [], None, None, 0
    for line in text.splitlines(keepends=True):
        m = re.match(r"^\s*(`{3,}|~{3,})", line)
        if m and start is None:
            start, marker = pos, m.group(1)
        elif m and line.strip().startswith(marker) and line.strip().strip(marker[0]) == "":
            ranges.append((start, pos + len(line)))
            start = None
        pos += len(line)
    if start is not None:
        ranges.append((start, len(text)))
    return ranges


def find_blocks(path, text):
    """Every results block of one document; raises UsageError on an unclosed or nested one."""
    out = []
    pos = 0
    fences = fenced_ranges(text)
    while True:
        m = OPEN_RE.search(text, pos)
        if not m:
            break
        if any(a <= m.start() < b for a, b in fences):
            pos = m.end()
            continue
        bid = m.group(1)
        line = text.count("\n", 0, m.start()) + 1
        close = CLOSE_FMT.format(bid)
        c = text.find(close, m.end())
        if c < 0:
            raise UsageError(f"{os.path.relpath(path, SOURCE)}:{line}: results block '{bid}' is not closed "
                             f"(expected '{close}')")
        nested = OPEN_RE.search(text, m.end(), c)
        if nested:
            raise UsageError(f"{os.path.relpath(path, SOURCE)}:{line}: results block '{bid}' holds another "
                             f"block '{nested.group(1)}' (expected them one after the other)")
        inline = "\n" not in text[m.end():c]
        out.append(Block(path, line, bid, m.end(), c, inline))
        pos = c + len(close)
    return out


def render(block, generated):
    """The content to put between the markers: inline as is, a block on its own lines."""
    generated = generated.strip("\n")
    return generated if block.inline else "\n" + generated + "\n"


def png_pixels(path):
    """(width, height, RGB bytes) of a PNG, decoded by ffmpeg (no Python image library needed)."""
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                            "stream=width,height", "-of", "csv=p=0", path], capture_output=True, text=True)
    w, h = (int(x) for x in probe.stdout.strip().split(","))
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True).stdout
    return w, h, raw


def image_difference(a, b):
    """Share of pixels whose channels differ by more than 16 levels; 1.0 when the sizes differ."""
    wa, ha, pa = png_pixels(a)
    wb, hb, pb = png_pixels(b)
    if (wa, ha) != (wb, hb) or len(pa) != len(pb):
        return 1.0
    differing = sum(1 for i in range(0, len(pa), 3)
                    if max(abs(pa[i] - pb[i]), abs(pa[i + 1] - pb[i + 1]), abs(pa[i + 2] - pb[i + 2])) > 16)
    return differing / (wa * ha)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(SOURCE, "build"))
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--write", action="store_true")
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--list", action="store_true")
    ap.add_argument("--timings", action="store_true", help="with --write: also the machine-dependent blocks")
    ap.add_argument("--only", default="", help="comma-separated block ids (default: all)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE")
    ap.add_argument("--images", action="store_true", help="also regenerate (--write) or compare (--check) images")
    ap.add_argument("files", nargs="*", help="documents (default: README.md and docs/**/*.md)")
    a = ap.parse_args()
    try:
        blocks, timings, images = load_generators()
        files = [os.path.abspath(f) for f in a.files] or doc_files()
        only = {x for x in a.only.split(",") if x}
        unknown_only = only - set(blocks) - set(images)
        if unknown_only:
            raise UsageError(f"--only {a.only}: no generator for {', '.join(sorted(unknown_only))}")
        found = []
        texts = {}
        for path in files:
            with open(path, encoding="utf-8") as f:
                texts[path] = f.read()
            for b in find_blocks(path, texts[path]):
                if b.id not in blocks:
                    raise UsageError(f"{b.where()}: results block '{b.id}' has no generator in "
                                     f"scripts/doc_results/ (expected one of the ids `--list` shows)")
                found.append(b)
        if a.list:
            for b in found:
                kind = "timing" if b.id in timings else "checked"
                print(f"{b.where()}: {b.id} ({kind}; {os.path.relpath(blocks[b.id].__code__.co_filename, SOURCE)})")
            for img in sorted(images):
                print(f"{img}: image")
            if not a.files:
                used = {b.id for b in found}
                for bid in sorted(set(blocks) - used):
                    print(f"(unused generator: {bid})")
            return 0
        if not (a.write or a.check):
            raise UsageError("give --write, --check or --list")
        if not os.path.exists(os.path.join(a.build, "apps", "swarmform")):
            raise UsageError(f"--build {a.build}: no apps/swarmform there (build first: scripts/build.sh)")
        selected = [b for b in found if not only or b.id in only]
        if a.check or not a.timings:
            skipped = [b for b in selected if b.id in timings]
            selected = [b for b in selected if b.id not in timings]
            for b in skipped:
                content = texts[b.path][b.start:b.end]
                if "measured on" not in content:
                    raise UsageError(f"{b.where()}: timing block '{b.id}' does not say where it was measured "
                                     f"(expected 'measured on <machine>' in its text)")
        ctx = Context(a.build, max(1, a.jobs), a.sets)
        try:
            ids = sorted({b.id for b in selected})
            made = dict(zip(ids, ctx.parallel(lambda bid: blocks[bid](ctx), ids)))
            stale = 0
            for path in files:
                mine = sorted((b for b in selected if b.path == path), key=lambda b: b.start)
                if not mine:
                    continue
                text = texts[path]
                pieces, last = [], 0
                for b in mine:
                    new = render(b, made[b.id])
                    old = text[b.start:b.end]
                    if old != new:
                        stale += 1
                        if a.check:
                            print(f"{b.where()}: results block '{b.id}' differs from what the code produces now "
                                  f"(run scripts/doc_results.py --write)")
                            for d in difflib.unified_diff(old.strip("\n").splitlines(), new.strip("\n").splitlines(),
                                                          "docs", "code", lineterm="", n=0):
                                print("    " + d)
                    pieces += [text[last:b.start], new]
                    last = b.end
                pieces.append(text[last:])
                if a.write:
                    new_text = "".join(pieces)
                    if new_text != text:
                        with open(path, "w", encoding="utf-8") as f:
                            f.write(new_text)
                        print(f"wrote {os.path.relpath(path, SOURCE)}")
            checked_images = 0
            if a.images:
                for img, fn in sorted(images.items()):
                    if only and img not in only:
                        continue
                    dest = os.path.join(ctx.tmp, "img_" + os.path.basename(img))
                    try:
                        tolerance = fn(ctx, dest) or 0.0
                    except (OSError, RuntimeError, subprocess.CalledProcessError) as e:
                        raise UsageError(f"{img}: could not draw it: {e}")
                    target = os.path.join(SOURCE, img)
                    if a.write:
                        shutil.copyfile(dest, target)
                        print(f"wrote {img}")
                    else:
                        checked_images += 1
                        share = image_difference(dest, target) if os.path.exists(target) else 1.0
                        if share > tolerance:
                            stale += 1
                            print(f"{img}: differs from what the code draws now ({100 * share:.2f}% of the pixels, "
                                  f"{100 * tolerance:.2f}% allowed; run scripts/doc_results.py --write --images)")
        finally:
            ctx.close()
        if a.check:
            n = len(selected) + checked_images
            what = "blocks and images" if checked_images else "blocks"
            print(f"doc_results: {n - stale} of {n} {what} current" + (f", {stale} stale" if stale else ""))
            return 1 if stale else 0
        return 0
    except UsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
