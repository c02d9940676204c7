# Robustness sweep (docs/uncertainty.md): the paper scenario with each controller, one uncertainty
# model at a time swept over growing values (`sweep:`, docs/bench.md "Sweep axes"). Success: the
# healthy agents reach entering >= 0.95 by 20 s with no collision. Failures stop agents at t = 8 s.
# ~180 runs, a few minutes on 2 cores: swarmform bench data/bench/robustness.yaml --out out/robustness
name: robustness
seeds: "1-5"
wall_limit_s: 120
planners:
  astar: {type: grid_astar, resolution: 0.5}
scenarios:
  - file: ../scenarios/paper.yaml
    name: guided
    time_limit_s: 20
    success: {entering: 0.95, within_s: 20, max_collisions: 0}
    set: {controller.name: guided, faults.at: 8}
  - file: ../scenarios/paper.yaml
    name: paper
    time_limit_s: 20
    success: {entering: 0.95, within_s: 20, max_collisions: 0}
    set: {controller.name: paper, faults.at: 8, communication.stale_steps: 50, controller.paper.safety_gap: 0.3}
  - file: ../scenarios/paper.yaml
    name: shape_assembly
    time_limit_s: 20
    success: {entering: 0.95, within_s: 20, max_collisions: 0}
    set: {controller.name: shape_assembly, faults.at: 8, communication.stale_steps: 50}
sweep:
  - {key: sensing.neighbour_noise, values: [0, 0.1, 0.2, 0.4], unit: m}
  - {key: communication.loss, values: [0, 0.3, 0.6, 0.9], unit: probability per link and step}
  - {key: faults.fraction, values: [0, 0.1, 0.2, 0.4], unit: fraction of agents}
