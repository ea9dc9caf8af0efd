#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "sim/motion.hpp"
#include "sim/neighbours.hpp"

using namespace relayfleet;

TEST_CASE("neighbour grid: finds every robot within reach, in increasing index", "[sim]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-50.0, 150.0);
  for (const double reach : {0.5, 2.4, 30.0}) {
    for (const int n : {0, 1, 10, 300}) {
      INFO("reach " << reach << ", " << n << " robots");
      std::vector<Vec2> p;
      for (int i = 0; i < n; ++i) p.push_back({coord(rng), coord(rng)});
      // Some on one spot and some on cell corners.
      if (n >= 10) {
        p[1] = p[0];
        p[2] = {0.0, 0.0};
        p[3] = {2.0 * reach, -2.0 * reach};
      }
      sim::NeighbourGrid grid(reach);
      grid.rebuild(p);
      std::vector<int> near;
      for (int q = 0; q < 200; ++q) {
        const Vec2 at = q < n ? p[q] : Vec2{coord(rng), coord(rng)};
        grid.near(at, &near);
        CHECK(std::is_sorted(near.begin(), near.end()));
        CHECK(std::adjacent_find(near.begin(), near.end()) == near.end());
        for (int i = 0; i < n; ++i) {
          if (fast_distance(p[i], at) <= reach) {
            CHECK(std::binary_search(near.begin(), near.end(), i));
          }
        }
        // Nothing farther than the two cells across (twice the reach each way).
        for (int i : near) CHECK(fast_distance(p[i], at) <= 4.0 * reach * 1.5);
      }
    }
  }
}
