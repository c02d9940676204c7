# Geometry family "polygons" (docs/geometries.md): a convex polygon, a non-convex L-shaped building
# across the straight line from the start to the goal, a building with a courtyard (a hole) and a
# thick polyline wall. The swarm plans around them with grid A* (default) or RRT* (--planner
# rrtstar) and forms the snowflake at the goal.
name: geo_polygons
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - type: polygon
    name: l_building   # non-convex: split into convex pieces
    vertices: [[22, 18], [30, 18], [30, 30], [18, 30], [18, 26], [26, 26], [26, 22], [22, 22]]
  - type: polygon
    name: courtyard    # a polygon with a hole
    vertices: [[6, 26], [14, 26], [14, 34], [6, 34]]
    holes: [[[8, 28], [12, 28], [12, 32], [8, 32]]]
  - type: polygon
    name: hexagon      # convex
    vertices: [[36, 10], [40, 11], [42, 15], [40, 19], [36, 18], [34, 14]]
  - type: polyline
    name: wall
    points: [[14, 22], [18, 18], [20, 13]]
    width: 0.8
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
