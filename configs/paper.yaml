# The paper's study (docs/design.md §7): all seven worlds, every method, 100 paired trials, simulated.
#   build/relayfleet batch configs/paper.yaml -o out/paper && build/relayfleet report out/paper -o out/paper-report
# docs/results.md is that report, set beside the paper's claims.
name: paper
worlds:
  - ../worlds/small-dense.yaml
  - ../worlds/small-sparse.yaml
  - ../worlds/medium-balanced.yaml
  - ../worlds/medium-high-capacity.yaml
  - ../worlds/large-warehouse.yaml
  - ../worlds/large-distribution.yaml
  - ../worlds/capacity-constrained.yaml
methods:
  - hungarian
  - hungarian-batched
  # The route solver gets a fixed iteration budget (deterministic, and within the study's time
  # budget); `relayfleet bench cvrp` measures what such budgets reach on CVRPLIB.
  - {method: cvrp, params: {iterations: 100}}
  - {method: cvrp, label: cvrp-all, params: {fleet: all, iterations: 100}}
  - vcst-geo
  - gmm-lloyd
  - vcst-rcp
trials: 100
seed: 1
simulate: true
sim:
  dt: 0.05             # s, the default; plans run event to event (docs/simulator.md, "Stepping")
check:
  tol_distance: 0.01
replays: none
