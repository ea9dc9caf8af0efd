# One long-haul scenario (worlds/long-haul.yaml: 32 robots with 1100 m of range in a 2 km corridor,
# half of the packages beyond any robot's direct reach) planned with every method, simulated,
# checked and replayed. The direct methods serve what their batteries allow and say which
# packages they cannot; the replays show each robot's range ring emptying.
#   build/relayfleet run configs/long-haul.yaml      (outputs in out/long-haul)
world: ../worlds/long-haul.yaml
seed: 1
output: out/long-haul
methods:
  - hungarian
  - hungarian-batched
  - vcst-rcp
  - cvrp
  - {method: cvrp, label: cvrp-all, params: {fleet: all}}
  # relay at its default budget (100 route-solver iterations without improvement per solve, all
  # within the default time limit: auto)
  - relay
render: {width: 1280, height: 720}
