# The relay study (docs/relays.md): the four worlds built around an operating limit, the seven
# paper worlds, each both unconstrained and with every robot confined to its Voronoi cell, and
# the mixed-fleet world campus-couriers; the direct and routing baselines, vcst-rcp, pdp and the
# relay planner; 50 paired trials, every plan simulated and checked. tools/relays.sh runs it and writes docs/relays.md:
#   build/relayfleet batch configs/relays.yaml -o out/relays && build/relayfleet report out/relays -o out/relays-report
# A plan that cannot meet a limit is a result (status infeasible), recorded in the table; the
# study's acceptance is that every run, feasible or not, passes its plan-vs-sim check.
name: relays
worlds:
  - ../worlds/zoned-floors.yaml
  - ../worlds/long-haul.yaml
  - ../worlds/tight-battery.yaml
  - ../worlds/deadline-rush.yaml
  - ../worlds/small-dense.yaml
  - ../worlds/small-sparse.yaml
  - ../worlds/medium-balanced.yaml
  - ../worlds/medium-high-capacity.yaml
  - ../worlds/large-warehouse.yaml
  - ../worlds/large-distribution.yaml
  - ../worlds/capacity-constrained.yaml
  - {path: ../worlds/small-dense.yaml, label: small-dense-voronoi, zones: voronoi}
  - {path: ../worlds/small-sparse.yaml, label: small-sparse-voronoi, zones: voronoi}
  - {path: ../worlds/medium-balanced.yaml, label: medium-balanced-voronoi, zones: voronoi}
  - {path: ../worlds/medium-high-capacity.yaml, label: medium-high-capacity-voronoi, zones: voronoi}
  - {path: ../worlds/large-warehouse.yaml, label: large-warehouse-voronoi, zones: voronoi}
  - {path: ../worlds/large-distribution.yaml, label: large-distribution-voronoi, zones: voronoi}
  - {path: ../worlds/capacity-constrained.yaml, label: capacity-constrained-voronoi, zones: voronoi}
  - ../worlds/campus-couriers.yaml
methods:
  - hungarian-batched
  # Route-solver budgets: 100 iterations without improvement, as in configs/paper.yaml, so that
  # the whole study fits its time budget; relay's `iterations` has the same meaning.
  - {method: cvrp, params: {iterations: 100}}
  - {method: cvrp, label: cvrp-all, params: {fleet: all, iterations: 100}}
  - vcst-rcp
  # pdp at the budget relay gives its own pdp candidate at iterations 100 (10 x, docs/relay.md).
  - {method: pdp, params: {iterations: 1000}}
  - {method: relay, params: {iterations: 100}}
trials: 50
seed: 1
simulate: true
sim:
  dt: 0.5                # s; as in configs/paper.yaml (the plan-vs-sim agreement does not depend on it)
  trajectory_rate: 0.05  # Hz; no replays are written, so few pose samples are kept
check:
  tol_distance: 0.01
replays: none
