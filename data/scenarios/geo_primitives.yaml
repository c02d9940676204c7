# Geometry family "primitives" (docs/geometries.md): circles, rotated boxes and an ellipse. The
# ellipse lies across the straight line from the start to the goal; the swarm plans around it with
# grid A* (default) or RRT* (--planner rrtstar) and forms the snowflake at the goal.
name: geo_primitives
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: ellipse, name: pond, center: [25, 25], radii: [8, 2], angle: -0.7853981634}
  - {type: box, name: shed, center: [16, 30], size: [6, 2], angle: 0.5}
  - {type: box, name: container, center: [32, 17], size: [5, 2.5], angle: -0.3}
  - {type: circle, name: rock1, center: [21, 14], radius: 1.5}
  - {type: circle, name: rock2, center: [31, 32], radius: 1.8}
  - {type: circle, name: rock3, center: [13, 22], radius: 1.0}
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
duration: 20
record_every: 10
shape:
  file: ../shapes/snowflake.pgm
  K: 30
  heading: 0
controller:
  name: paper
  paper:        # the gains of paper.yaml
    c1: 50.0
    c2: 4.0
    c3: 25.0
    lambda: 0.4
    exp_soft: 0.2
    safety: 1.0
    safety_gap: 0.02
  shape_assembly: {}
reference:
  speed: 5.0
  lookahead_steps: 100
planner:
  id: astar     # --planner rrtstar plans the same map with OMPL RRT*
  clearance: 3.0   # m: about the swarm's radius, as in paper.yaml
  time_budget_s: 1.0
  instances:
    astar: {type: grid_astar, resolution: 0.5}
    # Iteration caps (not the clock) end the search, so a seed gives the same path every time.
    rrtstar: {type: ompl_rrtstar, range: 5.0, improve_iterations: 1000, max_iterations: 50000}
