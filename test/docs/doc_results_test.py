#!/usr/bin/env python3
"""The results checker (scripts/doc_results.py) itself: a stale number, a changed default, an unknown or
unclosed block and an unlabelled timing must each fail with the document's line named; a current block
must pass. Usage: doc_results_test.py --build BUILD"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCRIPT = os.path.join(SOURCE, "scripts", "doc_results.py")


def run(build, *args):
    p = subprocess.run([sys.executable, SCRIPT, "--build", build] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    build = ap.parse_args().build
    failures = []

    def expect(what, got, code, needle):
        rc, out = got
        if rc != code or needle not in out:
            failures.append(f"{what}: expected exit {code} and '{needle}', got exit {rc}:\n{out}")

    with tempfile.TemporaryDirectory() as tmp:
        doc = os.path.join(tmp, "doc.md")
        with open(doc, "w") as f:
            f.write("# A page\n\nThe paper run: <!-- results: paper.seed1 -->t_enter95 1.00 s<!-- /results: paper.seed1 -->.\n")
        expect("a stale inline value", run(build, "--check", doc), 1, "doc.md:3: results block 'paper.seed1' differs")
        expect("writing it", run(build, "--write", doc), 0, "wrote")
        with open(doc) as f:
            text = f.read()
        if "t_enter95 1.00 s" in text or "collisions" not in text:
            failures.append(f"--write did not put the run's numbers in:\n{text}")
        expect("the written block", run(build, "--check", doc), 0, "1 of 1 blocks current")
        # A deliberate change of a default (the reference's speed) must fail the check of the same page.
        expect("a changed default", run(build, "--check", "--set", "reference.speed=4", doc), 1,
               "doc.md:3: results block 'paper.seed1' differs")
        # A generator quotes the run's own settings, not typed copies: the literal law's safety gap.
        rc, out = run(build, "--check", "--only", "paper.contrast", "--set", "controller.paper.safety_gap=0.05",
                      os.path.join(SOURCE, "README.md"))
        if rc != 1 or "keeps a 0.05 m gap" not in out:
            failures.append(f"paper.contrast does not follow controller.paper.safety_gap:\n{out}")
        expect("--write with --set", run(build, "--write", "--set", "reference.speed=4", doc), 2,
               "--set reference.speed=4: only with --check")
        with open(doc) as f:
            after = f.read()
        if after != text:
            failures.append("--check or a refused --write changed the document")

        bad = os.path.join(tmp, "bad.md")
        with open(bad, "w") as f:
            f.write("text\n<!-- results: no.such.block -->\nx\n<!-- /results: no.such.block -->\n")
        expect("an unknown id", run(build, "--check", bad), 2, "bad.md:2: results block 'no.such.block' has no generator")
        with open(bad, "w") as f:
            f.write("text\n\n<!-- results: paper.seed1 -->\nx\n")
        expect("an unclosed block", run(build, "--check", bad), 2, "bad.md:3: results block 'paper.seed1' is not closed")
        # A lost opening marker: the closing one must not pass silently (the numbers after it are unchecked).
        with open(bad, "w") as f:
            f.write("text\nt_enter95 1.00 s<!-- /results: paper.seed1 -->\n")
        expect("a stray closing marker", run(build, "--check", bad), 2, "bad.md:2: '<!-- /results: paper.seed1 -->' "
               "closes no results block")
        # An unclosed block whose closing marker appears only in an example further down: --write must not
        # replace the text between them (it would eat the paragraph and the fence's opening line).
        fenced = ("A <!-- results: paper.seed1 -->\nkeep me\n\n```text\nexample <!-- /results: paper.seed1 -->\n"
                  "```\nend\n")
        with open(bad, "w") as f:
            f.write(fenced)
        expect("a close marker only in a fence", run(build, "--write", bad), 2,
               "bad.md:1: results block 'paper.seed1' is not closed")
        with open(bad) as f:
            if f.read() != fenced:
                failures.append("--write changed a document it refused")
        with open(bad, "w") as f:
            f.write(fenced.split("\n\n", 1)[1] + "The syntax: `<!-- results: paper.seed1 -->`.\n")
        expect("markers in a fence and an inline code span are examples", run(build, "--check", bad), 0,
               "0 of 0 blocks current")
        # A file that cannot be read: one line naming it, exit 2 (1 would say "stale").
        latin = os.path.join(tmp, "latin.md")
        with open(latin, "wb") as f:
            f.write(b"caf\xe9\n")
        for what, path in (("a missing document", os.path.join(tmp, "nope.md")), ("a folder", tmp),
                           ("a document that is not UTF-8", latin)):
            rc, out = run(build, "--check", path)
            if rc != 2 or "cannot read it" not in out or "Traceback" in out:
                failures.append(f"{what}: expected exit 2 and 'cannot read it', got exit {rc}:\n{out}")
        # CRLF line endings survive --write (only the block's text changes), and the mode is kept.
        crlf = os.path.join(tmp, "crlf.md")
        with open(crlf, "wb") as f:
            f.write(b"line one\r\nA <!-- results: paper.seed1 -->x<!-- /results: paper.seed1 -->.\r\nend\r\n")
        os.chmod(crlf, 0o640)
        expect("writing a CRLF document", run(build, "--write", crlf), 0, "wrote")
        with open(crlf, "rb") as f:
            raw = f.read()
        if not raw.startswith(b"line one\r\nA <!-- results: paper.seed1 -->t_enter95 ") or \
                not raw.endswith(b"<!-- /results: paper.seed1 -->.\r\nend\r\n") or raw.count(b"\n") != 3 or \
                raw.count(b"\r\n") != 3:
            failures.append(f"--write changed a CRLF document beyond its block: {raw!r}")
        if os.stat(crlf).st_mode & 0o777 != 0o640:
            failures.append(f"--write changed the document's mode to {oct(os.stat(crlf).st_mode & 0o777)}")
        expect("the written CRLF document", run(build, "--check", crlf), 0, "1 of 1 blocks current")
        leftovers = [n for n in os.listdir(tmp) if n.startswith(".")]
        if leftovers:
            failures.append(f"--write left temporary files: {leftovers}")

        timing = os.path.join(tmp, "timing.md")
        with open(timing, "w") as f:
            f.write("<!-- results: perf.table -->\n| N | ns |\n<!-- /results: perf.table -->\n")
        expect("an unlabelled timing", run(build, "--check", timing), 2, "does not say where it was measured")

        # Images: the pixel comparison, then a figure that a changed default redraws must be reported.
        sys.path.insert(0, os.path.join(SOURCE, "scripts"))
        import doc_results
        white, boxed, wide = (os.path.join(tmp, n) for n in ("white.png", "boxed.png", "wide.png"))
        for path, extra in ((white, []), (boxed, ["-vf", "drawbox=x=0:y=0:w=4:h=5:color=black:t=fill"]),
                            (wide, [])):
            size = "40x10" if path == wide else "20x10"
            subprocess.run(["ffmpeg", "-v", "error", "-y", "-f", "lavfi", "-i", f"color=c=white:s={size}", "-frames:v",
                            "1"] + extra + [path], check=True)
        # 4 x 5 of 20 x 10 pixels turned black: a share of 20 / 200 = 0.1.
        for what, a, b, share in (("the same image", white, white, 0.0), ("a black box", white, boxed, 0.1),
                                  ("another size", white, wide, 1.0)):
            got = doc_results.image_difference(a, b)
            if abs(got - share) > 1e-9:
                failures.append(f"image_difference, {what}: {got}, expected {share}")
        corrupt = os.path.join(tmp, "corrupt.png")
        with open(corrupt, "wb") as f:
            f.write(b"not a png")
        try:
            doc_results.image_difference(white, corrupt)
            failures.append("image_difference of a file that is no image returned a share")
        except doc_results.UsageError as e:
            if "corrupt.png: not an image" not in str(e):
                failures.append(f"image_difference of a corrupt file: {e}")
        # A screenshot of the wrong moment (t = 19.5 s where the docs show t = 20 s) must not pass as current.
        if shutil.which("chromium"):
            sys.path.insert(0, os.path.join(SOURCE, "scripts", "doc_results"))
            import images
            ctx = doc_results.Context(build, 2, [])
            try:
                shot = os.path.join(tmp, "t19_5.png")
                tolerance = images.paper_replay(19.5)(ctx, shot)
                share = doc_results.image_difference(shot, os.path.join(SOURCE, "docs", "img", "replay_t20.png"))
                if share <= tolerance:
                    failures.append(f"the t = 19.5 s screenshot passes as the t = 20 s one ({100 * share:.3f}% of "
                                    f"the pixels differ, {100 * tolerance:.3f}% allowed)")
            finally:
                ctx.close()
        expect("a redrawn figure", run(build, "--check", "--images", "--only", "docs/img/door_trajectories.png",
                                       "--set", "reference.speed=4"), 1, "docs/img/door_trajectories.png: differs")
    if failures:
        print("\n\n".join(failures))
        return 1
    print("doc_results harness: 23 cases passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
