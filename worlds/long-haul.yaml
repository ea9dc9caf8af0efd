# long-haul: a 2 km corridor (a pipeline road, a tunnel) with the depot near its west end.
# Regime: range. Every robot may travel at most 1100 m in the whole mission, and robots are
# spread along the corridor. A direct trip costs |p_m - S| + |S - g|, so packages for the far
# part of the corridor are out of every robot's reach: 48 % of the packages fail the
# direct-reach test over seeds 1-20 (32-66 % per seed, docs/worlds.md). A plan must relay them
# east through robots stationed further along. Relaying costs a round trip per leg, so the fleet
# has 32 robots (35.2 km of range; with 16 robots, 17.6 km, no method delivered everything,
# docs/worlds.md).
name: long-haul
description: "2000 m x 100 m corridor, depot near the west end, 32 uniform robots with 1100 m range, 50 uniform goals"

workspace:
  rectangle: {width: 2000, height: 100}  # m

depot:
  position: [20, 50]                      # m, 20 m from the west end

robots:
  placement: uniform
  count: 32

goals:
  placement: uniform
  count: 50

range: 1100          # m, the same for every robot

capacity: 5          # packages per robot
speed: 1.5           # m/s
service_time: 3.0    # s
