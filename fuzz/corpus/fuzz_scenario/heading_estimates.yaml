# The paper's experiment (README, "The paper's experiment"): a 50 m x 50 m map, 10 point obstacles in a band across the
# straight line from the start to the goal, grid A* from (10, 10) to (40, 40), 30 agents starting
# around the start, the snowflake formed at the goal. Schema: docs/scenario.md.
name: paper
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:   # a band perpendicular to the diagonal, 1.1 m apart (too narrow for the planner's clearance)
  - {type: point, position: [21.04, 28.96]}
  - {type: point, position: [21.82, 28.18]}
  - {type: point, position: [22.60, 27.40]}
  - {type: point, position: [23.37, 26.63]}
  - {type: point, position: [24.15, 25.85]}
  - {type: point, position: [24.93, 25.07]}
  - {type: point, position: [25.71, 24.29]}
  - {type: point, position: [26.48, 23.52]}
  - {type: point, position: [27.26, 22.74]}
  - {type: point, position: [28.04, 21.96]}
start: [10, 10]
goal: [40, 40]
swarm:
  n: 30
  placement: {type: disc, radius: 4.0}
  body_radius: 0.2
  r_avoid: 1.5
  r_sense: 2.5
  v_max: 5.0
  informed_fraction: 0.2
dt: 0.01
duration: 20
record_every: 10
shape:
  file: ../shapes/snowflake.pgm
  K: 30
  heading: 0
controller:
  name: paper   # --controller shape_assembly runs the published baseline on the same scenario
  paper:        # gains of the paper law, tuned on seeds 1-30 (docs/scenario.md "Tuning")
    c1: 50.0      # entering: strong pull in the last gray rings (saturated at v_max far out)
    c2: 4.0       # exploration: fills the far arms within a few seconds of arrival
    c3: 25.0      # avoidance
    lambda: 0.4   # pheromone: lighter, so edge agents still see the black cells next to their neighbours
    exp_soft: 0.2
    safety: 1.0
    safety_gap: 0.02
  shape_assembly: {}   # the published defaults
reference:
  speed: 5.0          # m/s: arrival at the goal after ~9 s, as in the paper's Fig. 4
  lookahead_steps: 100
  heading_estimates: random
planner:
  id: astar
  clearance: 3.0   # m: about the swarm's radius, so the whole swarm clears the band's end
  instances:
    astar: {type: grid_astar, resolution: 0.5}
