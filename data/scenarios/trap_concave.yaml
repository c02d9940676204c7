# An unknown concave trap across the approach (issue 29): an L of two walls, its corner toward the
# goal and its open side toward the swarm, 11 m short of the goal, inside the reach of the shape's
# gray band. Neither wall is on the map (known: false); the swarm finds them on the way, plans around
# them, and the agents already in the gray band go around along the map's navigation field instead
# of pressing into the corner.
name: trap_concave
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: box, name: trap_north, center: [27, 32], size: [11, 1], known: false}
  - {type: box, name: trap_east, center: [32, 27], size: [1, 11], known: false}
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
record_every: 10
shape:
  file: ../shapes/snowflake.pgm
  K: 30
  heading: 0
controller:
  name: guided
reference:
  speed: 5.0
  lookahead_steps: 100
planner:
  id: astar
  clearance: 3.0
  instances:
    astar: {type: grid_astar, resolution: 0.5}
duration: 40
replan:
  enabled: true
