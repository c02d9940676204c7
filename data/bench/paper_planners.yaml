# Every planner on the paper's experiment, seeds 1-10: the README's planner comparison table.
#   swarmform bench data/bench/paper_planners.yaml --out out/paper_planners
name: paper_planners
seeds: "1-10"
wall_limit_s: 60
planners:
  straight: {type: straight}
  astar: {type: grid_astar, resolution: 0.5}
  ompl_rrtstar: {type: ompl_rrtstar, time_budget_s: 1.0}
  ompl_informed_rrtstar: {type: ompl_informed_rrtstar, time_budget_s: 1.0}
  ompl_rrtconnect: {type: ompl_rrtconnect, time_budget_s: 1.0}
  ompl_prm: {type: ompl_prm, time_budget_s: 1.0}
  ompl_prmstar: {type: ompl_prmstar, time_budget_s: 1.0}
  ompl_lazyprmstar: {type: ompl_lazyprmstar, time_budget_s: 1.0}
  ompl_bitstar: {type: ompl_bitstar, time_budget_s: 1.0}
  ompl_fmt: {type: ompl_fmt, time_budget_s: 1.0}
scenarios:
  - file: ../scenarios/paper.yaml
    name: paper
    time_limit_s: 20
    success: {entering: 0.95, within_s: 15}
