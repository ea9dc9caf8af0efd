# tight-battery: an 800 m x 200 m yard with the depot on its west wall and small batteries.
# Regime: range, fleet-wide. Each robot's range is drawn per seed in [900, 1000] m: enough for
# any one package from the depot (no package fails the direct-reach test, seeds 1-20), far too
# little for the three robots at the depot's bay to carry the load: within their ranges they
# can move the packages only 27-38 % of the way they must go (their range budget,
# docs/bounds.md), by any plan. So a direct plan must call in the robots parked at posts
# 240-545 m away, whose drive to the depot eats a quarter to over half of their range; they
# alone could not deliver 0-18 % of the packages directly (figures in docs/worlds.md). Relays
# let them work from where they are.
name: tight-battery
description: "800 m x 200 m yard, depot on the west wall, 3 robots at its bay and 15 at far posts, range 900-1000 m, 40 uniform goals"

workspace:
  rectangle: {width: 800, height: 200}   # m

depot:
  position: [10, 100]                     # m, on the west wall

robots:
  placement: explicit
  positions:
    - [25, 85]                            # the depot's bay: 3 robots
    - [25, 115]
    - [40, 100]
    - [250, 40]                           # far posts, three rows of five
    - [325, 40]
    - [400, 40]
    - [475, 40]
    - [550, 40]
    - [250, 100]
    - [325, 100]
    - [400, 100]
    - [475, 100]
    - [550, 100]
    - [250, 160]
    - [325, 160]
    - [400, 160]
    - [475, 160]
    - [550, 160]

goals:
  placement: uniform
  count: 40

range: {min: 900, max: 1000}   # m, drawn per robot and seed, uniform, after every point

capacity: 2          # packages per robot
speed: 1.5           # m/s
service_time: 2.0    # s
