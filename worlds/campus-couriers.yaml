# campus-couriers: a 600 m x 400 m campus served by a mixed fleet. Regime: mixed fleets and
# fixed transfer points. Packages wait at three stores (origin clusters around each store's
# loading bay) and go to doors all over the campus; each weighs 1 or 2 units. Two fast carts of
# capacity 12 (3 m/s) must return to their garage; twelve slow couriers of capacity 2 (1.2 m/s)
# are spread over the campus and may finish anywhere. Handoffs happen only at four hubs, so a
# cart that brings a load from a store to a hub leaves it where a courier can take it on. There
# is no depot. docs/worlds.md §5.
name: campus-couriers
description: "600 m x 400 m campus, no depot, 90 packages from 3 stores to doors everywhere, 2 fast carts and 12 slow couriers, 4 hubs"

workspace:
  rectangle: {width: 600, height: 400}   # m

fleet:
  - label: cart
    placement: explicit
    positions: [[300, 20], [310, 20]]      # m, the garage by the south gate
    capacity: 12                          # size units
    speed: 3.0                            # m/s
    end: start                            # back to the garage
  - label: courier
    placement: uniform                    # wherever the last shift left them
    count: 12
    capacity: 2                           # size units
    speed: 1.2                            # m/s, walking pace

origins:
  placement: clustered                    # loading bays of the three stores
  centres: [[80, 320], [300, 200], [520, 80]]   # m
  spread: 4.0                             # m

goals:
  placement: uniform                      # doors everywhere on the campus
  count: 90

sizes: {min: 1, max: 2}                   # size units, drawn per package
transfer_points: [[150, 100], [450, 100], [150, 300], [450, 300]]   # m, the hubs
service_time: 3.0                         # s
