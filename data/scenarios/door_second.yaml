# A second door closing within min_interval_s of the first replan (issue 29): a wall at x = 25 with
# three openings. Door A closes the lower-middle opening on the first path at 2.5 s; the swarm plans
# again through the upper opening, whose door B closes at 3.0 s, 0.5 s later and so inside
# replan.min_interval_s (1 s). The refused blocked replan fires once the interval allows (3.5 s), and
# the swarm takes the bottom opening, which stays open.
name: door_second
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: box, name: wall_1, center: [25, 2], size: [1, 4]}
  - {type: box, name: wall_2, center: [25, 16], size: [1, 8]}
  - {type: box, name: wall_3, center: [25, 34], size: [1, 8]}
  - {type: box, name: wall_4, center: [25, 48], size: [1, 4]}
  - {type: box, name: door_a, center: [25, 25], size: [1, 10], motion: {appear: 2.5}}
  - {type: box, name: door_b, center: [25, 42], size: [1, 8], motion: {appear: 3.0}}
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
  stall_s: 0
  lookahead_m: 30
