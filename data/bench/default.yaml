# The bundled benchmark suite: `swarmform bench` with no CONFIG runs this (docs/bench.md).
# 7 scenarios (6 tasks under the default law, plus the paper task under the literal law) x every registered planner x 5 seeds, the whole pipeline per run (plan, then the swarm).
# Budgets are small so the suite finishes in a few minutes on 2 cores. The OMPL planners stop by
# their own iteration counts (improve_iterations after the first solution, e.g. 1000 for RRT*;
# ~0.1-0.3 s here; max_iterations defaults to 0 = no cap) well before the 1 s budget, which keeps
# every run reproducible from its seed; the budget only binds on a heavily loaded machine.
name: default
seeds: "1-5"
wall_limit_s: 60
planners:
  straight: {type: straight}                      # no global planner: the straight segment (baseline)
  astar: {type: grid_astar, resolution: 0.5}      # the paper's planner
  ompl_rrtstar: {type: ompl_rrtstar, time_budget_s: 1.0}
  ompl_informed_rrtstar: {type: ompl_informed_rrtstar, time_budget_s: 1.0}
  ompl_rrtconnect: {type: ompl_rrtconnect, time_budget_s: 1.0}
  ompl_prm: {type: ompl_prm, time_budget_s: 1.0}
  ompl_prmstar: {type: ompl_prmstar, time_budget_s: 1.0}
  ompl_lazyprmstar: {type: ompl_lazyprmstar, time_budget_s: 1.0}
  ompl_bitstar: {type: ompl_bitstar, time_budget_s: 1.0}
  ompl_fmt: {type: ompl_fmt, time_budget_s: 1.0}
scenarios:
  - file: ../scenarios/paper.yaml      # the paper's experiment (30 agents, 10 point obstacles)
    name: paper
    time_limit_s: 20
    success: {entering: 0.95, within_s: 20}
  - file: ../scenarios/paper.yaml      # the same task under the literal paper law (eqs. 14-18), its own row
    name: paper_literal
    time_limit_s: 20
    success: {entering: 0.95, within_s: 20}
    set: {controller.name: paper}
  - file: scenarios/u_trap.yaml
    time_limit_s: 22
    success: {entering: 0.95, within_s: 22}
  - file: scenarios/corridor.yaml
    time_limit_s: 22
    success: {entering: 0.95, within_s: 22}
  - file: scenarios/maze.yaml
    time_limit_s: 30
    success: {entering: 0.95, within_s: 30}
  - file: scenarios/clutter.yaml
    time_limit_s: 22
    success: {entering: 0.95, within_s: 22}
  - file: scenarios/office.yaml
    time_limit_s: 30
    success: {entering: 0.95, within_s: 30}
