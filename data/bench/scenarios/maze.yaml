# Maze (bench suite): walls that make the path switch back twice, a stub in the middle corridor and a
# dead end beside the goal. The straight line from the start to the goal crosses both long walls.
# Schema: docs/scenario.md.
name: maze
map:
  bounds: [0, 0, 40, 40]
obstacles:
  - {type: polyline, points: [[0, 0], [40, 0], [40, 40], [0, 40], [0, 0]], width: 0.6}  # outer wall
  - {type: polyline, points: [[0, 13], [30, 13]], width: 1.0}    # switchback 1 (gap on the right)
  - {type: polyline, points: [[10, 27], [40, 27]], width: 1.0}   # switchback 2 (gap on the left)
  - {type: polyline, points: [[20, 13], [20, 19]], width: 1.0}   # stub in the middle corridor
  - {type: polyline, points: [[24, 27], [24, 40]], width: 1.0}   # dead end right of the goal
start: [5, 5]
goal: [13, 34]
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
