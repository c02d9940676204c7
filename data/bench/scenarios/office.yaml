# MovingAI map (bench suite): maps/office.map, this project's own 48 x 48 octile map (three rooms, two
# doors, tree clusters; made by data/bench/make_suite.py), read by the movingai_map obstacle type at
# 1 m per cell. Schema: docs/scenario.md.
name: office
map:
  bounds: [0, 0, 48, 48]
obstacles:
  - {type: movingai_map, file: ../maps/office.map, resolution: 1.0, origin: [0, 0]}
start: [6, 6]
goal: [41, 41]
duration: 30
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
