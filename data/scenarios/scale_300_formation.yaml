# The paper's experiment at N = 300 (issue 12): paper.yaml's swarm, band and snowflake with 300 agents on a
# 100 m x 100 m map. By eq. 3 the cell side grows with sqrt(N) (0.386 m -> 1.22 m on the same raster), so the
# snowflake is ~3.2x wider than at N = 30 and would stick out of the 50 m map; the start, the goal and the
# obstacle band are moved apart so the layer (raster + K cells of gray band per side) fits. Schema: docs/scenario.md.
name: scale_300_formation
seed: 1
map:
  bounds: [0, 0, 100, 100]
obstacles:   # a band perpendicular to the diagonal, 1.1 m apart (too narrow for the planner's clearance)
  - {type: point, position: [33.54, 41.46]}
  - {type: point, position: [34.32, 40.68]}
  - {type: point, position: [35.10, 39.90]}
  - {type: point, position: [35.87, 39.13]}
  - {type: point, position: [36.65, 38.35]}
  - {type: point, position: [37.43, 37.57]}
  - {type: point, position: [38.21, 36.79]}
  - {type: point, position: [38.98, 36.02]}
  - {type: point, position: [39.76, 35.24]}
  - {type: point, position: [40.54, 34.46]}
start: [15, 15]
goal: [60, 60]
swarm:
  n: 300
  placement: {type: disc, radius: 12.0}
  body_radius: 0.2
  r_avoid: 1.5
  r_sense: 2.5
  v_max: 5.0
  informed_fraction: 0.2
dt: 0.01
duration: 40
record_every: 50
shape:
  file: ../shapes/snowflake.pgm
  K: 30
  heading: 0
controller:
  name: guided  # --controller paper (the literal law), shape_assembly runs the published baseline on the same scenario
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
  lookahead_steps: 100  # carrot 5 m ahead on the path
planner:
  id: astar
  clearance: 3.0   # m: about the swarm's radius, so the whole swarm clears the band's end
  instances:
    astar: {type: grid_astar, resolution: 0.5}
