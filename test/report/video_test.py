#!/usr/bin/env python3
"""`swarmform run --video`: the paper run as an MP4 (201 frames, 800 x 800: one frame per recorded state,
0.1 s apart, 20 s) and a short run as a GIF, checked with ffprobe; a wrong extension and a missing ffmpeg
are one-line errors with exit 2; in traffic.yaml's video a moving disc is drawn where it is at t = 0 and 10 s. Exit 77 (CTest: skipped) when ffmpeg/ffprobe are not installed (after the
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


def frame_rgb(video, index, w, h):
    """Frame `index` of the video as rgb24 bytes."""
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", video, "-vf", "select=eq(n\\,%d)" % index, "-vframes", "1",
                          "-f", "rawvideo", "-pix_fmt", "rgb24", "-"], capture_output=True, check=True).stdout
    check(len(raw) == 3 * w * h, "frame %d decodes to %d x %d rgb (%d bytes)" % (index, w, h, len(raw)))
    return raw


def check_moving_obstacles(swarmform, source, work):
    """traffic.yaml's cart_a (a disc of radius 0.8 m on the loop (12, 22) -> (22, 12) -> back at 1.5 m/s) is
    drawn where it is at each frame: at t = 10 s 15 m along the loop, 0.858 m back from (22, 12), i.e. at
    (21.393, 12.607). The 800 x 800 frame of the 50 m map has 780 / 50 = 15.6 px/m and its origin at
    (10, 790), so that is pixel (343.7, 593.3); its start (12, 22) is pixel (197.2, 446.8)."""
    video = os.path.join(work, "traffic.mp4")
    subprocess.run([swarmform, "run", os.path.join(source, "data", "scenarios", "traffic.yaml"), "--out",
                    os.path.join(work, "traffic"), "--no-figures", "--no-replay", "--quiet", "--force",
                    "--set", "duration=10", "--video", video], check=False)  # exit 1: not formed yet at 10 s
    orange = (232, 131, 15)

    def near_orange(raw, x, y):
        o = 3 * (y * 800 + x)
        return max(abs(raw[o + i] - orange[i]) for i in range(3)) <= 40, tuple(raw[o:o + 3])

    first, last = frame_rgb(video, 0, 800, 920), frame_rgb(video, 100, 800, 920)
    ok0, rgb0 = near_orange(first, 197, 447)
    check(ok0, "cart_a is orange at its start (12, 22) in frame 0 (%s)" % (rgb0,))
    ok1, rgb1 = near_orange(last, 344, 593)
    check(ok1, "cart_a is orange at (21.39, 12.61) in frame 100, t = 10 s (%s)" % (rgb1,))
    gone, rgb2 = near_orange(last, 197, 447)
    check(not gone, "at t = 10 s cart_a is no longer drawn at its start (%s)" % (rgb2,))


def main():
    swarmform, source = sys.argv[1], sys.argv[2]
    scenario = os.path.join(source, "data", "scenarios", "paper.yaml")
    work = tempfile.mkdtemp(prefix="video_test_")
    try:
        base = [swarmform, "run", scenario, "--out", os.path.join(work, "out"), "--no-figures", "--no-replay", "--quiet", "--force"]
        bad = subprocess.run(base + ["--set", "duration=0.1", "--video", os.path.join(work, "x.avi")],
                             capture_output=True, text=True)
        check(bad.returncode == 2 and bad.stderr.count("\n") == 1 and "not a video file name (expected a name ending in "
              ".mp4 or .gif)" in bad.stderr, "a wrong extension is a one-line error, exit 2: %r" % bad.stderr)
        # Refused before the run (issue 31): nothing was written.
        check(not os.path.exists(os.path.join(work, "out")), "a refused --video name leaves no output folder")
        env = dict(os.environ, PATH=os.path.join(work, "empty"))
        none = subprocess.run(base + ["--set", "duration=0.1", "--video", os.path.join(work, "x.mp4")],
                              capture_output=True, text=True, env=env)
        check(none.returncode == 2 and none.stderr.count("\n") == 1 and "ffmpeg was not found on PATH" in none.stderr,
              "no ffmpeg on PATH is a one-line error, exit 2: %r" % none.stderr)
        if not shutil.which("ffmpeg") or not shutil.which("ffprobe"):
            print("SKIPPED: ffmpeg/ffprobe are not installed (scripts/install_deps.sh installs ffmpeg)")
            return 77
        mp4 = os.path.join(work, "paper.mp4")
        subprocess.run(base + ["--video", mp4], check=True)
        w, h, frames = probe(mp4)
        print("paper.mp4: %d bytes, %dx%d, %d frames" % (os.path.getsize(mp4), w, h, frames))
        check((w, h) == (800, 920), "the video is 800 x 920 (a square map, then the legend and metric strip)")
        check(frames == 201, "one frame per recorded state: 20 s / 0.1 s + 1 = 201 frames (%d)" % frames)
        gif = os.path.join(work, "short.gif")
        # A 1 s run misses the success criterion (exit 1) but writes its outputs and the video.
        subprocess.run(base + ["--set", "duration=1", "--video", gif], check=False)
        w, h, frames = probe(gif)
        check((w, h, frames) == (800, 920, 11), "a 1 s run as GIF: 11 frames of 800 x 920 (%d, %d, %d)" % (w, h, frames))
        check_moving_obstacles(swarmform, source, work)
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
