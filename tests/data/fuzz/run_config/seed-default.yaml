# The bundled run: one medium-sized scenario, every method, one output folder.
# `tools/run.sh` runs it; `relayfleet run configs/default.yaml -o DIR` writes elsewhere.
world: ../worlds/medium-balanced.yaml   # relative to this file
seed: 1                                 # sampling seed: the same seed gives the same scenario
output: out/default                     # relative to the working directory
methods:
  - hungarian
  - hungarian-batched
  - vcst-geo
  - vcst-rcp
  - gmm-lloyd
  - cvrp                                # minimum-distance trips (few robots, long makespan)
  - {method: cvrp, label: cvrp-all, params: {fleet: all}}   # every robot gets trips
  - {method: relay, params: {iterations: 5000}}   # same route-solver budget as cvrp above
