# deadline-rush: a 400 m x 300 m site where every package must be delivered within 10 minutes.
# Regime: deadline. The depot is on the west wall, the robots wait at a charging bay 310 m east
# of it, and the goals lie in three fixed delivery areas near the depot. The shortest direct
# plan (cvrp, fleet=min) calls in a single robot and sends it on every trip: over seeds 1-20 its
# makespan is 1830-2162 s (mean 1983 s, 2839 m), far past the 600 s deadline. Spreading the trips
# over the fleet (cvrp, fleet=all) meets it in 409-509 s (mean 454 s) at 47 % more distance
# (4162 m). A plan must buy time with distance; docs/worlds.md has the figures.
name: deadline-rush
description: "400 m x 300 m site, depot on the west wall, 8 robots at a bay 310 m away, 36 goals near the depot, deadline"

workspace:
  rectangle: {width: 400, height: 300}   # m

depot:
  position: [20, 150]                     # m, on the west wall

robots:
  placement: clustered
  count: 8
  centres: [[330, 150]]                   # m, the charging bay
  spread: 15.0                            # m

goals:
  placement: clustered
  count: 36
  centres: [[100, 80], [100, 220], [180, 150]]   # m, fixed delivery areas
  spread: 25.0                            # m

deadline: 600        # s, every package delivered by then

capacity: 4          # packages per robot
speed: 1.5           # m/s
service_time: 2.0    # s
