# A quick study: a few trials of two small worlds, every method, simulated and checked.
# Used by the tests (kill -9 and resume, shards); runs in well under a minute.
#   build/relayfleet batch configs/quick.yaml -o out/quick && build/relayfleet report out/quick -o out/quick-report
name: quick
worlds:
  - ../worlds/small-dense.yaml          # paths relative to this file
  - ../worlds/small-sparse.yaml
methods:
  - hungarian
  - hungarian-batched
  - vcst-geo
  - vcst-rcp
  - gmm-lloyd
trials: 4            # trial t samples every world with seed `seed + t`; all methods share it
seed: 1000
simulate: true       # simulate every plan in Box2D and check it against the prediction
sim:
  dt: 0.1            # s
check:
  tol_distance: 0.01 # relative plan-vs-sim fleet distance
replays: none        # or `first`: replay.mp4 and still.png of trial 0 of each world and method
