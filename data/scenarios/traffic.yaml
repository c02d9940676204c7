# Crossing traffic (docs/dynamic.md "Scenarios"): three discs of radius 0.8 m shuttle across the
# planned path at 1.5-2 m/s (below half of v_max = 5 m/s) while the swarm flies it. The planner plans
# once; the agents' avoidance accounts for each disc's velocity.
name: traffic
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: circle, name: cart_a, center: [12, 22], radius: 0.8, motion: {waypoints: [[22, 12]], speed: 1.5}}
  - {type: circle, name: cart_b, center: [30, 18], radius: 0.8, motion: {waypoints: [[18, 30]], speed: 2.0}}
  - {type: circle, name: cart_c, center: [25, 37], radius: 0.8, motion: {waypoints: [[37, 25]], speed: 1.8}}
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
duration: 25
