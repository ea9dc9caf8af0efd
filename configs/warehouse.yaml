# Walls and shelves, one run: the MovingAI warehouse (worlds/warehouse-movingai.yaml), every
# method, each plan simulated, checked and replayed along the aisles (docs/obstacles.md).
#   build/relayfleet run configs/warehouse.yaml
# The VCST methods plan only an open plane: their plans are unsupported, with the reason.
world: ../worlds/warehouse-movingai.yaml   # relative to this file
seed: 1
output: out/warehouse
time_limit: auto
methods:
  - hungarian
  - hungarian-batched
  - vcst-rcp
  - cvrp
  - {method: relay, params: {iterations: 5000}}
  - pdp
