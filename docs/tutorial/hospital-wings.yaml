# hospital-wings: docs/tutorial/hospital.yaml with operating limits (docs/tutorial.md, step 6).
# The floor is split into a west and an east wing that share the wall x = 40 m; each robot may
# not leave the wing it starts in, and each battery lasts 350 m.
name: hospital-wings
description: "the hospital floor of docs/tutorial.md in two wings, each robot confined to its own, batteries of 350 m"

workspace:
  rectangle: {width: 80, height: 40}   # m, origin [0, 0] at the south-west corner

depot:
  position: [2, 20]                     # m, the pharmacy's hatch

robots:
  placement: explicit
  positions:                            # m, posts along the corridor (y = 20)
    - [6, 18]
    - [6, 22]
    - [30, 18]
    - [30, 22]
    - [55, 18]
    - [55, 22]

goals:
  placement: clustered
  count: 30
  centres: [[15, 34], [40, 34], [65, 34], [25, 6], [60, 6]]   # m, the wards' stations
  spread: 4.0                           # m, standard deviation around a station

capacity: 2          # packages a robot carries at once
speed: 1.0           # m/s, walking pace
service_time: 5.0    # s, at every pickup, handoff and delivery

zones:
  - polygon: [[0, 0], [40, 0], [40, 40], [0, 40]]     # west wing, holds the pharmacy
  - polygon: [[40, 0], [80, 0], [80, 40], [40, 40]]   # east wing
range: 350           # m, the most each robot may travel in the mission
