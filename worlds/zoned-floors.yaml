# zoned-floors: a two-wing building, 240 m x 120 m, whose robots may not leave their own part.
# Regime: zones. Five adjacent rectangles (lobby, hall, west wing, east wing south and north
# floors) each hold 2-4 robots at fixed posts; the depot is at the lobby's entrance and goals
# are everywhere. A plan must hand packages over across shared walls: only goals in the lobby
# can be delivered directly (89 % of the packages fail the direct-reach test over seeds 1-20,
# 86-97 % per seed; docs/worlds.md), and the east wing's north floor does not touch the lobby,
# so its packages need two handoffs.
name: zoned-floors
description: "240 m x 120 m building in 5 zones (lobby, hall, wings), 15 robots at posts, depot at the lobby door, 90 uniform goals"

workspace:
  rectangle: {width: 240, height: 120}   # m

depot:
  position: [120, 5]                      # m, lobby entrance on the south wall

robots:
  placement: explicit                     # posts well inside their zones: each zone gets its robots
  positions:
    - [110, 20]                           # lobby (zones[0]): 3
    - [130, 20]
    - [120, 35]
    - [110, 85]                           # hall (zones[1]): 2
    - [130, 95]
    - [30, 30]                            # west wing (zones[2]): 4
    - [60, 30]
    - [30, 90]
    - [60, 90]
    - [175, 20]                           # east wing, south floor (zones[3]): 3
    - [215, 20]
    - [195, 45]
    - [175, 80]                           # east wing, north floor (zones[4]): 3
    - [215, 80]
    - [195, 105]

goals:
  placement: uniform
  count: 90

# Each robot belongs to the zone it starts in. Shared walls: lobby-hall, lobby-west,
# lobby-east south, hall-west, hall-east south, hall-east north, east south-east north.
zones:
  - polygon: [[90, 0], [150, 0], [150, 50], [90, 50]]        # lobby, holds the depot
  - polygon: [[90, 50], [150, 50], [150, 120], [90, 120]]    # hall
  - polygon: [[0, 0], [90, 0], [90, 120], [0, 120]]          # west wing
  - polygon: [[150, 0], [240, 0], [240, 60], [150, 60]]      # east wing, south floor
  - polygon: [[150, 60], [240, 60], [240, 120], [150, 120]]  # east wing, north floor

capacity: 3          # packages per robot
speed: 1.5           # m/s
service_time: 2.0    # s
