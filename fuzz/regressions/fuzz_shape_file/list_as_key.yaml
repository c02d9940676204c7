? [polygon, holes]
: [[0, 0], [1, 0], [1, 1]]
cell_size: 0.1
