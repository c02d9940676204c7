# The four example plugins in one scenario: an arc_wall obstacle, the pursuit controller, the
# regular_polygon shape source; the spread metric adds a column to every run's outputs. Load them with
#   swarmform --plugin libarc_wall_geometry.so --plugin libpursuit_controller.so \
#             --plugin libregular_polygon_shape.so --plugin libspread_metric.so run scenario.yaml
name: plugins_example
seed: 1
map:
  bounds: [0, 0, 40, 40]
obstacles:
  - {type: arc_wall, name: bend, center: [20, 20], radius: 6, width: 1, from: -0.8, to: 2.4}
start: [8, 8]
goal: [32, 32]
swarm:
  n: 12
  placement: {type: disc, radius: 3.0}
dt: 0.01
duration: 8
record_every: 20
shape:
  type: regular_polygon
  sides: 6
  cells: 40
controller:
  name: pursuit
  pursuit: {gain: 2}
reference:
  speed: 5.0
planner:
  id: astar
  clearance: 2.0
  instances:
    astar: {type: grid_astar, resolution: 0.5}
success: {entering: 0, coverage: 0}   # an example to run, not a result to pass: exit 0 when it ran
