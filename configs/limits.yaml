# Operating limits (docs/design.md §9): the four worlds built around a limit, and the seven
# paper worlds with every robot confined to its Voronoi cell. A few trials, planned and
# bounded but not simulated: a check that every world and override loads and runs. Plans may
# be infeasible under the limits; that is a result, recorded in the table.
#   build/relayfleet batch configs/limits.yaml -o out/limits
name: limits
worlds:
  - ../worlds/zoned-floors.yaml
  - ../worlds/long-haul.yaml
  - ../worlds/tight-battery.yaml
  - ../worlds/deadline-rush.yaml
  - {path: ../worlds/small-dense.yaml, label: small-dense-voronoi, zones: voronoi}
  - {path: ../worlds/small-sparse.yaml, label: small-sparse-voronoi, zones: voronoi}
  - {path: ../worlds/medium-balanced.yaml, label: medium-balanced-voronoi, zones: voronoi}
  - {path: ../worlds/medium-high-capacity.yaml, label: medium-high-capacity-voronoi, zones: voronoi}
  - {path: ../worlds/large-warehouse.yaml, label: large-warehouse-voronoi, zones: voronoi}
  - {path: ../worlds/large-distribution.yaml, label: large-distribution-voronoi, zones: voronoi}
  - {path: ../worlds/capacity-constrained.yaml, label: capacity-constrained-voronoi, zones: voronoi}
methods:
  - hungarian-batched
  - {method: cvrp, params: {iterations: 100}}   # a small fixed budget, as in configs/paper.yaml
  - vcst-rcp
trials: 3
seed: 1
simulate: false
