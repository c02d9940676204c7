#!/usr/bin/env python3
"""`swarmform run --video`: the paper run as an MP4 (201 frames, 800 x 800: one frame per recorded state,
0.1 s apart, 20 s) and a short run as a GIF, checked with ffprobe; a wrong extension and a missing ffmpeg
are one-line errors with exit 2. Exit 77 (CTest: skipped) when ffmpeg/ffprobe are not installed (after the
error checks, which need neither)."""
import os
import shutil
import subprocess
import sys
import tempfile


def check(cond, what):
    if not cond:
        sys.exit("FAIL: " + what)
    print("ok:", what)


def probe(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames,width,height", "-of", "csv=p=0", path],
                         capture_output=True, text=True, check=True).stdout.strip()
    w, h, frames = out.split(",")[:3]
    return int(w), int(h), int(frames)


def main():
    swarmform, source = sys.argv[1], sys.argv[2]
    scenario = os.path.join(source, "data", "scenarios", "paper.yaml")
    work = tempfile.mkdtemp(prefix="video_test_")
    try:
        base = [swarmform, "run", scenario, "--out", os.path.join(work, "out"), "--no-figures", "--no-replay", "--quiet", "--force"]
        bad = subprocess.run(base + ["--set", "duration=0.1", "--video", os.path.join(work, "x.avi")],
                             capture_output=True, text=True)
        check(bad.returncode == 2 and bad.stderr.count("\n") == 1 and "expected a file name ending in .mp4 or .gif"
              in bad.stderr, "a wrong extension is a one-line error, exit 2: %r" % bad.stderr)
        env = dict(os.environ, PATH=os.path.join(work, "empty"))
        none = subprocess.run(base + ["--set", "duration=0.1", "--video", os.path.join(work, "x.mp4")],
                              capture_output=True, text=True, env=env)
        check(none.returncode == 2 and none.stderr.count("\n") == 1 and "ffmpeg not found on PATH" in none.stderr,
              "no ffmpeg on PATH is a one-line error, exit 2: %r" % none.stderr)
        if not shutil.which("ffmpeg") or not shutil.which("ffprobe"):
            print("SKIPPED: ffmpeg/ffprobe are not installed (scripts/install_deps.sh installs ffmpeg)")
            return 77
        mp4 = os.path.join(work, "paper.mp4")
        subprocess.run(base + ["--video", mp4], check=True)
        w, h, frames = probe(mp4)
        print("paper.mp4: %d bytes, %dx%d, %d frames" % (os.path.getsize(mp4), w, h, frames))
        check((w, h) == (800, 800), "the video is 800 x 800 (a square map)")
        check(frames == 201, "one frame per recorded state: 20 s / 0.1 s + 1 = 201 frames (%d)" % frames)
        gif = os.path.join(work, "short.gif")
        # A 1 s run misses the success criterion (exit 1) but writes its outputs and the video.
        subprocess.run(base + ["--set", "duration=1", "--video", gif], check=False)
        w, h, frames = probe(gif)
        check((w, h, frames) == (800, 800, 11), "a 1 s run as GIF: 11 frames of 800 x 800 (%d, %d, %d)" % (w, h, frames))
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
