# Dynamic environments (docs/dynamic.md): the same grid planner without and with replanning during
# the run, and the incremental D* Lite replanning, on a door that closes, a wall that is not on the
# map and crossing traffic. Success: entering >= 0.95 by the end with no collision.
# 90 runs, about half a minute on 2 cores: swarmform bench data/bench/dynamic.yaml --out out/dynamic
name: dynamic
seeds: "1-10"
wall_limit_s: 120
planners:
  astar: {type: grid_astar, resolution: 0.5, replan: false}
  astar_replan: {type: grid_astar, resolution: 0.5, replan: true}
  dstar_replan: {type: dstar_lite, resolution: 0.5, replan: true}
scenarios:
  - file: ../scenarios/door.yaml
    success: {entering: 0.95, max_collisions: 0}
  - file: ../scenarios/unknown_wall.yaml
    success: {entering: 0.95, max_collisions: 0}
  - file: ../scenarios/traffic.yaml
    success: {entering: 0.95, max_collisions: 0}
