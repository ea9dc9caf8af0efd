# office-floor: one floor of an office building, an L of 110 m x 40 m (lobby and east wing)
# and 40 m x 50 m (west wing), with walls and doors as obstacles (0.2 m thick).
# Regime: walls and zones. The floor has three wings, one convex zone each, whose robots stay
# in their own wing: the lobby (depot at its south entrance, a reception desk), the west wing
# (open-plan desk islands and a meeting room) and the east wing (eight rooms off a corridor,
# each with a 2 m door). The wings meet only at two 3 m doors, and handoffs happen only there
# (transfer_points at the doors' middles), so every package for a wing is carried to its door
# by a lobby robot and taken on by a robot of that wing, which drives through corridors and
# doors, never through a wall.
name: office-floor
description: "L-shaped office floor (110 m x 90 m) in 3 wings with walls and doors, 11 robots, 60 goals, handoffs at the 2 doors between wings"

workspace:
  polygon: [[0, 0], [110, 0], [110, 40], [40, 40], [40, 90], [0, 90]]   # m, an L

robot_radius: 0.3                         # m

obstacles:
  # Between the lobby and the west wing (y = 40) and the east wing (x = 40): a door in each,
  # x in [18.5, 21.5] and y in [18.5, 21.5]; the two walls meet at the L's inner corner.
  - {box: [[0, 39.9], [18.5, 40.1]]}
  - [[21.5, 39.9], [39.9, 39.9], [39.9, 21.5], [40.1, 21.5], [40.1, 40], [40, 40], [40, 40.1],
     [21.5, 40.1]]
  - {box: [[39.9, 0], [40.1, 18.5]]}
  # Lobby: the reception desk.
  - {box: [[14, 12], [26, 14]]}
  # East wing: the corridor's walls (y = 17 and y = 23), a 2 m door at each room's middle.
  - {box: [[40.1, 16.9], [47.75, 17.1]]}
  - {box: [[49.75, 16.9], [65.25, 17.1]]}
  - {box: [[67.25, 16.9], [82.75, 17.1]]}
  - {box: [[84.75, 16.9], [100.25, 17.1]]}
  - {box: [[102.25, 16.9], [110, 17.1]]}
  - {box: [[40.1, 22.9], [47.75, 23.1]]}
  - {box: [[49.75, 22.9], [65.25, 23.1]]}
  - {box: [[67.25, 22.9], [82.75, 23.1]]}
  - {box: [[84.75, 22.9], [100.25, 23.1]]}
  - {box: [[102.25, 22.9], [110, 23.1]]}
  # East wing: the walls between rooms, four rooms of 17.5 m on each side of the corridor.
  - {box: [[57.4, 0], [57.6, 16.9]]}
  - {box: [[74.9, 0], [75.1, 16.9]]}
  - {box: [[92.4, 0], [92.6, 16.9]]}
  - {box: [[57.4, 23.1], [57.6, 40]]}
  - {box: [[74.9, 23.1], [75.1, 40]]}
  - {box: [[92.4, 23.1], [92.6, 40]]}
  # West wing: four desk islands and a meeting room in the north-west corner (door x in [8, 10]).
  - {box: [[6, 50], [16, 53]]}
  - {box: [[24, 50], [34, 53]]}
  - {box: [[6, 60], [16, 63]]}
  - {box: [[24, 60], [34, 63]]}
  - {box: [[0, 74.9], [8, 75.1]]}
  - [[10, 74.9], [20.1, 74.9], [20.1, 90], [19.9, 90], [19.9, 75.1], [10, 75.1]]

depot:
  position: [20, 2]                       # m, the lobby's south entrance

robots:
  placement: explicit                     # each robot belongs to the wing it starts in
  positions:
    - [10, 5]                             # lobby (zones[0]): 3
    - [30, 5]
    - [20, 25]
    - [20, 45]                            # west wing (zones[1]): 3
    - [20, 57]
    - [30, 80]
    - [45, 20]                            # east wing (zones[2]): 5, in the corridor and a room
    - [60, 20]
    - [80, 20]
    - [100, 20]
    - [50, 8]

goals:
  placement: uniform                      # anywhere a robot fits: rooms, corridors, open plan
  count: 60

zones:
  - polygon: [[0, 0], [40, 0], [40, 40], [0, 40]]        # lobby
  - polygon: [[0, 40], [40, 40], [40, 90], [0, 90]]      # west wing
  - polygon: [[40, 0], [110, 0], [110, 40], [40, 40]]    # east wing

transfer_points: [[20, 40], [40, 20]]     # m, the middles of the two doors between wings

capacity: 3
speed: 1.2
service_time: 2.0
