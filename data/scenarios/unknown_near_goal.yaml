# Unknown obstacles near the goal (issue 29): four posts 6-9 m from the goal, in the shape's gray band,
# none on the map (known: false). The agents find them as they arrive; the replans and the map's
# navigation field take the agents pressed against one around it.
name: unknown_near_goal
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: box, name: post_sw, center: [34, 34], size: [2, 2], known: false}
  - {type: box, name: post_w, center: [32, 40], size: [1.5, 3], known: false}
  - {type: box, name: post_s, center: [40, 32], size: [3, 1.5], known: false}
  - {type: circle, name: post_se, center: [46, 35], radius: 1.0, known: false}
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
