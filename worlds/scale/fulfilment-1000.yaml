# fulfilment-1000: a warehouse-sized day of work for planning at scale (docs/budgets.md). A
# 1000 m square with the dock at its centre, 50 robots and 1,000 goals spread uniformly, the
# density of relayfleet's planner benchmark. Kept out of worlds/ itself so that the studies and
# tests that take every shipped world stay small; configs/scale.yaml runs it.
name: fulfilment-1000
description: "1000 m square, central depot, 50 uniform robots, 1,000 uniform goals, capacity 4"

workspace:
  rectangle: {width: 1000, height: 1000}   # m

depot:
  position: [500, 500]                      # m, the centre

robots:
  placement: uniform
  count: 50

goals:
  placement: uniform
  count: 1000

capacity: 4          # packages per robot
speed: 1.5           # m/s
service_time: 2.0    # s
