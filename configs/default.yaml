# The bundled run: one medium-sized scenario, every method, one output folder.
# `tools/run.sh` runs it; `relayfleet run configs/default.yaml -o DIR` writes elsewhere.
world: ../worlds/medium-balanced.yaml   # relative to this file
seed: 1                                 # sampling seed: the same seed gives the same scenario
output: out/default                     # relative to the working directory
# Planning time of every method that searches (cvrp, relay, pdp): auto = 5 s + 1 s per 400 goals, at
# most 50 s; a number of seconds; or 0 for none. A method's own params may set it too, and an
# `iterations` budget given without any time limit runs without one (deterministic).
time_limit: auto
methods:
  - hungarian
  - hungarian-batched
  - vcst-geo
  - vcst-rcp
  - gmm-lloyd
  - cvrp                                # minimum-distance trips (few robots, long makespan)
  - {method: cvrp, label: cvrp-all, params: {fleet: all}}   # every robot gets trips
  - {method: relay, params: {iterations: 5000}}   # cvrp's iterations, within the same time limit
  - pdp                                 # pickup and delivery routes without transfers
