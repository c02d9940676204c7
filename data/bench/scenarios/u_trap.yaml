# U-shaped trap (bench suite): a cup open towards the start sits on the straight line to the goal.
# Without a global planner the swarm follows the line into the cup and stays in the local minimum the
# paper's introduction warns of; a planner leads it around an arm. Schema: docs/scenario.md.
name: u_trap
map:
  bounds: [0, 0, 40, 40]
obstacles:
  - {type: polyline, points: [[13, 29], [22, 29], [22, 11], [13, 11]], width: 1.0}
start: [6, 20]
goal: [33, 20]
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
