# The bench tests' config: 1 scenario x 2 planners x 3 seeds = 6 short runs.
name: tiny_replan
seeds: "1-3"
wall_limit_s: 120
planners:
  straight: {type: straight}
  astar: {type: grid_astar, resolution: 0.5, replan: false}
  astar_replan: {type: grid_astar, resolution: 0.5, replan: true}
scenarios:
  - file: tiny.yaml
    time_limit_s: 6
    success: {entering: 0.9}
