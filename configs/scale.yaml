# Planning at scale: one 1,000-goal, 50-robot scenario planned by every method at its default
# budget, simulated, checked and replayed. cvrp and relay search until their time limit (auto:
# 5 s + 1 s per 400 goals, here 7.5 s) or until they converge; on a terminal they show their
# progress while they do (docs/budgets.md).
#   build/relayfleet run configs/scale.yaml              (outputs in out/scale)
#   build/relayfleet run configs/scale.yaml --time-limit 30
world: ../worlds/scale/fulfilment-1000.yaml
seed: 1
output: out/scale
methods:
  - hungarian
  - hungarian-batched
  - vcst-geo
  - vcst-rcp
  - gmm-lloyd
  - cvrp
  - {method: cvrp, label: cvrp-all, params: {fleet: all}}
  - relay
render: {width: 1280, height: 720}
