# lorr-warehouse: the League of Robot Runners warehouse "long corridor, large"
# (worlds/maps/README.md), at 1 m a cell: 500 m x 140 m of 12 m shelves in long rows, each
# served by the corridor of service cells beside it, with emitter stations along the west and
# east edges and the top and bottom walls.
# Regime: walls and shelves at scale: about 2,300 shelf rectangles. Packages leave one emitter
# station on the west edge and go to shelf faces anywhere on the floor; robots start anywhere in
# the aisles, so most first legs already cross shelves. The map's length (500 m) makes the trip
# to the far end ten times the trip to the near shelves.
name: lorr-warehouse
description: "League of Robot Runners warehouse_long_corridor_large at 1 m a cell (500 m x 140 m), dock at a west emitter, 20 robots in the aisles, 200 goals at shelf faces"

map:
  file: maps/lorr_warehouse_long_corridor_large.map   # relative to this file
  cell: 1.0                                           # m

robot_radius: 0.3                         # m

depot:
  position: [1.5, 71.5]                   # m, the emitter cell E at row 68, column 1

robots:
  placement: uniform                      # uniform over free space
  count: 20

goals:
  placement: shelf_faces                  # service cells and other free cells beside a shelf
  count: 200

capacity: 4
speed: 1.5
service_time: 3.0
