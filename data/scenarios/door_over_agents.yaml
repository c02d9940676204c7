# A door that closes while agents are in the opening (issue 29): the wall of door.yaml, but its door
# closes the lower opening at 5.5 s, when the swarm is passing through it. The agents it lands on are
# pushed out to the nearer side (those contacts are counted apart, as the door's:
# dynamic.appeared_over_agents); the blocked replan starts outside the door, and the agents cut off
# on the far side go on to the goal while those behind go round through the upper opening.
name: door_over_agents
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: box, name: wall_south, center: [25, 10], size: [1, 20]}
  - {type: box, name: wall_middle, center: [25, 34], size: [1, 8]}
  - {type: box, name: wall_north, center: [25, 49], size: [1, 2]}
  - {type: box, name: door, center: [25, 25], size: [1, 10], motion: {appear: 5.5}}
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
