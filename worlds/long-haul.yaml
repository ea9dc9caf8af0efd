# long-haul: a 2 km corridor (a pipeline road, a tunnel) with the depot near its west end.
# Regime: range. Every robot may travel at most 1100 m in the whole mission, and robots are
# spread along the corridor. A direct trip costs |p_m - S| + |S - g|, so packages for the far
# part of the corridor are out of every robot's reach: 50 % of the packages fail the
# direct-reach test over seeds 1-20 (34-80 % per seed, docs/worlds.md). A plan must relay them
# east through robots stationed further along; the fleet's ranges are enough for that (range
# budget 135-211 % of what the packages need).
name: long-haul
description: "2000 m x 100 m corridor, depot near the west end, 16 uniform robots with 1100 m range, 50 uniform goals"

workspace:
  rectangle: {width: 2000, height: 100}  # m

depot:
  position: [20, 50]                      # m, 20 m from the west end

robots:
  placement: uniform
  count: 16

goals:
  placement: uniform
  count: 50

range: 1100          # m, the same for every robot

capacity: 5          # packages per robot
speed: 1.5           # m/s
service_time: 3.0    # s
