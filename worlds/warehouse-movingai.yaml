# warehouse-movingai: a real warehouse floor, the MovingAI benchmark map warehouse-20-40-10-2-1
# (worlds/maps/README.md), at 1 m a cell: 321 m x 123 m inside an outer wall, open staging
# areas 50 m deep on the west and east sides, and between them 800 shelves of 10 m x 2 m (20
# along each of 40 rows), with 1 m aisles between the rows and 1 m gaps between shelves.
# Regime: walls and shelves. The dock is on the west wall; robots wait in the staging area;
# every package goes to a shelf face (the free cell in front of a shelf). Robots (radius 0.3 m)
# drive around the shelves, so a package's distance is its path through the aisles, not the
# straight line, and the long east-west runs along the cross aisles are what relays can share.
name: warehouse-movingai
description: "MovingAI warehouse-20-40-10-2-1 at 1 m a cell (321 m x 123 m), dock on the west wall, 20 robots in the staging area, 200 goals at shelf faces"

map:
  file: maps/warehouse-20-40-10-2-1.map   # relative to this file; the workspace is the map
  cell: 1.0                               # m, a cell's side

robot_radius: 0.3                         # m, the robots' disc (the default with a map)

depot:
  position: [1.5, 61.5]                   # m, the free cell at the middle of the west wall

robots:
  placement: clustered                    # parked around the staging area's middle
  count: 20
  centres: [[25.5, 61.5]]                 # m
  spread: 10.0                            # m

goals:
  placement: shelf_faces                  # free cells beside a shelf (not beside the outer wall)
  count: 200                              # offset 0.5 m and spacing 1 m: half a cell and a cell

capacity: 4
speed: 1.5
service_time: 3.0
