#!/usr/bin/env python3
"""The results checker (scripts/doc_results.py) itself: a stale number, a changed default, an unknown or
unclosed block and an unlabelled timing must each fail with the document's line named; a current block
must pass. Usage: doc_results_test.py --build BUILD"""
import argparse
import os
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
        with open(doc) as f:
            after = f.read()
        if after != text:
            failures.append("--check changed the document")

        bad = os.path.join(tmp, "bad.md")
        with open(bad, "w") as f:
            f.write("text\n<!-- results: no.such.block -->\nx\n<!-- /results: no.such.block -->\n")
        expect("an unknown id", run(build, "--check", bad), 2, "bad.md:2: results block 'no.such.block' has no generator")
        with open(bad, "w") as f:
            f.write("text\n\n<!-- results: paper.seed1 -->\nx\n")
        expect("an unclosed block", run(build, "--check", bad), 2, "bad.md:3: results block 'paper.seed1' is not closed")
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
        expect("a redrawn figure", run(build, "--check", "--images", "--only", "docs/img/door_trajectories.png",
                                       "--set", "reference.speed=4"), 1, "docs/img/door_trajectories.png: differs")
    if failures:
        print("\n\n".join(failures))
        return 1
    print("doc_results harness: 11 cases passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
