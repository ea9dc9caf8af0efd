# Walls and shelves (docs/obstacles.md): the three obstacle worlds — the MovingAI warehouse, the
# League of Robot Runners warehouse and an office floor with walls, doors, wing zones and
# transfer points at the doors — with every method, 100 trials each, every plan simulated and
# checked. The VCST methods refuse obstacles (their runs are unsupported, with the reason).
#   build/relayfleet batch configs/obstacles.yaml -o out/obstacles --threads 2
#   build/relayfleet report out/obstacles -o out/obstacles-report --require-checks
# The study's acceptance: every planned run simulates with no violation and passes its check.
name: obstacles
worlds:
  - ../worlds/warehouse-movingai.yaml
  - ../worlds/lorr-warehouse.yaml
  - ../worlds/office-floor.yaml
methods:
  - hungarian
  - hungarian-batched
  # Iteration budgets instead of time limits, so that the study is deterministic and fits.
  - {method: cvrp, params: {iterations: 100}}
  - {method: pdp, params: {iterations: 1000}}
  - {method: relay, params: {iterations: 100}}
  - vcst-rcp
trials: 100
seed: 1
simulate: true
sim:
  trajectory_rate: 0.05  # Hz; no replays are written, so few pose samples are kept
check:
  tol_distance: 0.01
replays: none
