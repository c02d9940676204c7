# Geometry family "GeoJSON" (docs/geometries.md): data/maps/campus.geojson, an L-shaped building
# across the straight line from the start to the goal, a building with a courtyard, a garden wall
# (LineString + width), trees (Point + radius) and a MultiPolygon kiosk. The swarm plans around them
# with grid A* (default) or RRT* (--planner rrtstar) and forms the snowflake at the goal.
name: geo_geojson
seed: 1
map:
  bounds: [0, 0, 50, 50]
obstacles:
  - {type: geojson, file: ../maps/campus.geojson}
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
