# A door that closes on the planned corridor (docs/dynamic.md "Scenarios"): a wall across the map at
# x = 25 with two openings. The planner takes the lower one, on the straight line to the goal; a door
# closes it at t = 2.5 s, while the swarm is on its way. The upper opening stays open. With
# replan.enabled the swarm plans again from its negotiated reference when the door blocks the path
# ahead; without it the swarm piles up at the door.
name: door
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: box, name: wall_south, center: [25, 10], size: [1, 20]}
  - {type: box, name: wall_middle, center: [25, 34], size: [1, 8]}
  - {type: box, name: wall_north, center: [25, 49], size: [1, 2]}
  - {type: box, name: door, center: [25, 25], size: [1, 10], motion: {appear: 2.5}}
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
