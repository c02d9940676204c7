# A wall that is not on the map (docs/dynamic.md "Scenarios"): it stands across the first planned
# path, but the planner does not see it (known: false) until an agent comes within sensing range
# (replan.sense_range, default swarm.r_sense). With replan.enabled the swarm then plans around it from
# its negotiated reference; without it the swarm presses against the wall.
name: unknown_wall
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: box, name: hidden_wall, center: [25, 25], size: [1, 26], known: false}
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
duration: 30
replan:
  enabled: true
