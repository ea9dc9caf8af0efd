#include "planner/core/search_clock.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace relayfleet {

SearchClock::SearchClock(double time_limit, Callback on_progress)
    : start_(std::chrono::steady_clock::now()),
      time_limit_(time_limit),
      on_progress_(std::move(on_progress)) {}

double SearchClock::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double SearchClock::remaining() const {
  if (!limited()) return std::numeric_limits<double>::infinity();
  return std::max(0.0, time_limit_ - elapsed());
}

double SearchClock::share(int solves) const {
  if (!limited()) return 0.0;
  return std::max(1e-3, remaining() / std::max(1, solves));
}

void SearchClock::report(const std::string& stage, double best_cost) const {
  if (on_progress_) on_progress_({stage, best_cost, elapsed(), time_limit_});
}

}  // namespace relayfleet
