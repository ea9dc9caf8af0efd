# order-picking: a 120 m x 80 m warehouse floor where orders are picked from shelves and taken
# to packing. Regime: requests from anywhere, with robots that come home. There is no depot:
# each package waits at a shelf slot (5 rows of 9 slots, a slot drawn per package and seed, so
# several packages may wait at one slot), goes to one of three packing stations on the east wall
# (drop spots around each station) and weighs 1 or 2 units against a capacity of 4. Every robot
# must finish at the charger it starts from, and the drive back counts. A plan must chain
# pickups along the aisles instead of shuttling from one dock; docs/worlds.md §5.
name: order-picking
description: "120 m x 80 m floor, no depot, 60 packages from 45 shelf slots to 3 packing stations, 8 robots ending at their chargers"

workspace:
  rectangle: {width: 120, height: 80}    # m

fleet:
  - label: picker
    placement: explicit                   # chargers along the south wall
    positions:
      - [10, 3]
      - [22, 3]
      - [34, 3]
      - [46, 3]
      - [58, 3]
      - [70, 3]
      - [82, 3]
      - [94, 3]
    capacity: 4                           # size units: two large totes or four small ones
    speed: 1.5                            # m/s
    end: start                            # back to its charger

origins:
  placement: sites                        # each package at one shelf slot, drawn per package
  positions:
    grid: {from: [15, 15], to: [95, 67], count: [9, 5]}   # m, 9 slots x 5 rows, 10 m x 13 m apart

goals:
  placement: clustered                    # drop spots at three packing stations
  count: 60
  centres: [[112, 18], [112, 40], [112, 62]]   # m, the stations on the east wall
  spread: 1.5                             # m

sizes: {min: 1, max: 2}                   # size units, drawn per package
service_time: 2.0                         # s
