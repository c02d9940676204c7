name: moving
seed: 7
map: {bounds: [-5, -5, 30, 25]}
obstacles:
  - {type: circle, center: [10, 10], radius: 1.5, motion: {velocity: [0.5, -0.3]}}
  - {type: box, center: [20, 5], size: [1, 4], motion: {appear: 0.5, disappear: 3}, known: false}
  - {type: circle, center: [25, 20], radius: 0.5, motion: {waypoints: [[20, 20], [20, 15]], speed: 1.0}}
  - {type: box, center: [15, 5], size: [2, 4], angle: 0.3}
  - {type: polygon, vertices: [[20, 10], [24, 10], [24, 14], [22, 12], [20, 14]]}
  - {type: polyline, points: [[0, 20], [5, 20], [5, 15]], width: 0.3}
  - {type: ellipse, center: [5, 5], radii: [1, 0.5]}
start: [0, 0]
goal: [25, 20]
swarm: {n: 8, placement: {type: grid, spacing: 1.0}, body_radius: 0.2, r_avoid: 0.9, r_sense: 2.0, v_max: 3}
dt: 0.02
duration: 3
shape:
  polygon: [[[0, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4]]]
  resolution: 0.2
  K: 10
controller: {name: shape_assembly}
planner:
  id: rrt
  instances:
    rrt: {type: straight}
replan: {enabled: true, lookahead_m: 8, check_period_s: 0.2, stall_s: 3, stall_progress_m: 0.4, stall_lag_m: 2, period_s: 5, horizon_s: 1, min_interval_s: 0.5, sense_range: 3}
