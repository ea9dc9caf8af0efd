# hospital-floor: the world of docs/tutorial.md. One floor of a hospital, 80 m x 40 m, with the
# pharmacy on the west wall; six delivery robots wait at fixed posts along the corridor and
# carry medicine to five wards (packages cluster around each ward's nurses' station).
name: hospital-floor
description: "80 m x 40 m hospital floor, pharmacy on the west wall, 6 robots at posts, 30 deliveries to 5 wards"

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
