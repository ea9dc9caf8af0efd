# The study of docs/tutorial.md: the hospital floor without and with its operating limits, eight
# trials each, four methods, every plan simulated and checked, a replay of each world's first
# trial for every method.
#   build/relayfleet batch docs/tutorial/study.yaml -o out/hospital-study
name: hospital
worlds:
  - hospital.yaml                       # paths relative to this file
  - hospital-wings.yaml
methods:
  - hungarian-batched
  - {method: cvrp, params: {iterations: 500, time_limit: 0}}    # a fixed budget: the same bytes on every machine
  - vcst-rcp
  - {method: relay, params: {iterations: 500, time_limit: 0}}
trials: 8            # trial t samples each world with seed `seed + t`
seed: 1
simulate: true       # simulate every plan in Box2D and check it against the prediction
replays: first       # replay.mp4 and still.png of trial 0 of each world and method
