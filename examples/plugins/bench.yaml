# The example plugins in a bench: 1 scenario x 1 planner x 2 seeds (runs.csv gains final_spread).
name: plugins_example
seeds: "1-2"
wall_limit_s: 120
planners:
  astar: {type: grid_astar, resolution: 0.5}
scenarios:
  - file: scenario.yaml
    time_limit_s: 4
    success: {entering: 0.5}
