# A 3D scenario (docs/3d.md): six numbers in map.bounds make it 3D. A small block of a city for a
# drone swarm: two buildings extruded from 2D footprints (`heights`), a hut read from an STL mesh, a
# bridge, a round tower, a tree (a cylinder trunk under an OctoMap canopy), a cone-shaped spruce, a
# balloon, a leaning pole (a rotated capsule), a turned crate and a pyramid roof (a convex
# polyhedron). The mesh and the OctoMap are written by ../maps/make_3d.py. The swarm flies in 2D
# only for now (swarmform run refuses a 3D scenario); `swarmform plan` plans it.
name: city3d
seed: 1
map:
  bounds: [0, 0, 0, 60, 40, 20]
obstacles:
  - {name: hall, type: box, center: [20, 20], size: [8, 30], heights: [0, 14]}
  - {name: depot, type: polygon, vertices: [[34, 4], [44, 4], [44, 14], [38, 18], [34, 14]], heights: [0, 9]}
  - {name: hut, type: mesh, file: ../maps/hut.stl, scale: 8, position: [28, 26, 0]}
  - {name: bridge, type: cuboid, center: [29, 10, 8], size: [12, 3, 1.5], rpy: [0, 0.1, 0]}
  - {name: tower, type: cylinder, center: [48, 28, 10], radius: 3, length: 20}
  - {name: trunk, type: cylinder, center: [8, 32, 3], radius: 0.4, length: 6}
  - {name: canopy, type: octomap, file: ../maps/canopy.bt, position: [6, 30, 6]}
  - {name: spruce, type: cone, center: [4, 20, 4], radius: 2, length: 8}
  - {name: balloon, type: sphere, center: [30, 12, 12], radius: 3}
  - {name: pole, type: capsule, center: [52, 10, 5], radius: 0.3, length: 10, rpy: [0.3, 0, 0]}
  - {name: crate, type: cuboid, center: [12, 8, 1], size: [3, 2, 2], rpy: [0, 0, 0.6]}
  - {name: roof, type: polyhedron, vertices: [[34, 4, 9], [44, 4, 9], [44, 14, 9], [34, 14, 9], [39, 9, 12]]}
start: [4, 6, 2]
goal: [56, 36, 6]
swarm:
  n: 20
  body_radius: 0.2
  r_avoid: 1.5
  r_sense: 2.5
  v_max: 5.0
shape:
  file: ../shapes/snowflake.pgm
planner:
  id: rrtstar
  clearance: 1.0
  time_budget_s: 5
  instances:
    rrtstar: {type: ompl_rrtstar, max_iterations: 20000}
    prm: {type: ompl_prm}
    bitstar: {type: ompl_bitstar}
