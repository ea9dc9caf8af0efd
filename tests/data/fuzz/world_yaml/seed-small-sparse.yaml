# small-sparse: a small campus corner with few, scattered goals and a depot in a corner.
# Goals are uniform, so there is no demand structure for a demand-aware method to exploit;
# robots wait at five fixed posts (explicit positions), the same in every trial.
name: small-sparse
description: "200 m square, depot in the south-west corner, 5 robots at fixed posts, 24 uniform goals"

workspace:
  rectangle: {width: 200, height: 200}   # m, corner at the origin

depot:
  position: [5, 5]                        # m, 5 m in from the south-west corner

robots:
  placement: explicit                     # five posts: the four quarter centres and the middle
  positions:
    - [50, 50]
    - [150, 50]
    - [100, 100]
    - [50, 150]
    - [150, 150]

goals:
  placement: uniform
  count: 24

capacity: 3          # packages per robot
speed: 1.5           # m/s
service_time: 2.0    # s
