# The worlds of the general form (docs/worlds.md §5): packages from shelf slots and stores,
# robots that return to their chargers, a mixed fleet, fixed transfer points. Every method, a
# few trials, planned, bounded, simulated and checked. A method that does not plan a feature of
# these worlds records its rows as unsupported, with the reason; that is a result, not a
# failure of the study.
#   build/relayfleet batch configs/general.yaml -o out/general
name: general
worlds:
  - ../worlds/order-picking.yaml
  - ../worlds/campus-couriers.yaml
methods:
  - hungarian
  - hungarian-batched
  - {method: cvrp, params: {iterations: 100}}   # a small fixed budget, as in configs/paper.yaml
  - vcst-geo
  - vcst-rcp
  - gmm-lloyd
  - {method: relay, params: {iterations: 100}}
  - {method: pdp, params: {iterations: 2000}}
trials: 3
seed: 1
simulate: true
