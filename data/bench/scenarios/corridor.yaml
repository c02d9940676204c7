# Narrow corridor (bench suite): two blocks leave a 4 m wide, 20 m long passage between the start
# (below it) and the goal (above it): 1 m of free width for a path that keeps 1.5 m clearance (the
# narrow-passage case of sampling planners), and the swarm has to stream through it. The straight line
# from the start to the goal runs into the lower block. Schema: docs/scenario.md.
name: corridor
map:
  bounds: [0, 0, 50, 30]
obstacles:
  - {type: box, center: [25, 6.5], size: [20, 13]}
  - {type: box, center: [25, 23.5], size: [20, 13]}
start: [5, 5]
goal: [45, 25]
duration: 22
swarm:
  n: 20
  placement: {type: disc}
  body_radius: 0.2
  r_avoid: 1.5
  r_sense: 2.5
  v_max: 5.0
dt: 0.01
record_every: 10
shape:
  file: ../../shapes/snowflake.pgm
controller:
  name: guided  # the default law (the suite compares planners under it); the paper gains below serve --controller paper
  paper: {c1: 50.0, c2: 4.0, c3: 25.0, lambda: 0.4}   # the paper scenario's tuned gains
reference:
  speed: 3.5
  lookahead_steps: 100
planner:
  id: astar
  clearance: 1.5
