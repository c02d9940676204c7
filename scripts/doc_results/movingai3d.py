"""The MovingAI 3D voxel benchmark (docs/3d.md): the bundled 4x4x4 fixture's problems solved by
`swarmform plan --scen`, and (a timing) 3D against 2D grid A* expansions per second."""
import csv
import io
import json
import os
import subprocess

from perf import machine

FIXTURE = "data/maps/floor4.3dmap.3dscen"


def floor4(ctx):
    _, out = ctx.command(["plan", "--scen", FIXTURE])
    rows = ["| start | goal | published optimum | grid A* length | status |", "|---|---|---|---|---|"]
    for r in csv.DictReader(io.StringIO(out)):
        start = f"({r['start_x']}, {r['start_y']}, {r['start_z']})"
        goal = f"({r['goal_x']}, {r['goal_y']}, {r['goal_z']})"
        rows.append(f"| {start} | {goal} | {float(r['optimal']):.6f} | {float(r['length']):.6f} | {r['status']} |")
    return "\n".join(rows)


BENCH_FILTER = "BM_AStar_Random20/1024$|BM_VoxelAStar_Random/128/20$"


def expansions(ctx):
    exe = os.path.join(ctx.build, "perf", "astar_bench")
    out = subprocess.run([exe, f"--benchmark_filter={BENCH_FILTER}", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True).stdout
    names = {"BM_AStar_Random20/1024": "2D, 1024 x 1024, 20% blocked, 8 neighbours",
             "BM_VoxelAStar_Random/128/20": "3D, 128 x 128 x 128, 20% blocked, 26 neighbours"}
    rows = ["| grid A* case | expansions per search | million expansions / CPU s |", "|---|---|---|"]
    for b in json.loads(out)["benchmarks"]:
        rows.append(f"| {names.get(b['name'], b['name'])} | {b['expansions']:.0f} | {b['expansions_per_s'] / 1e6:.2f} |")
    return "\n".join(rows) + (f"\n\nmeasured on {machine()} (`perf/astar_bench "
                              f"--benchmark_filter='{BENCH_FILTER}'`).")


BLOCKS = {"movingai3d.floor4": floor4, "movingai3d.expansions": expansions}
TIMINGS = {"movingai3d.expansions"}
