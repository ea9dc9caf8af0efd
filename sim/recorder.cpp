#include "sim/recorder.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>
#include <string>

namespace relayfleet::sim {
namespace {

// Stable by time; the pending lists are short and nearly always in order already.
template <class T>
void sort_by_time(std::vector<T>* items) {
  const auto earlier = [](const T& a, const T& b) { return a.t < b.t; };
  if (!std::is_sorted(items->begin(), items->end(), earlier)) {
    std::stable_sort(items->begin(), items->end(), earlier);
  }
}

// How many of the (sorted) items are earlier than `before`.
template <class T>
std::size_t count_before(const std::vector<T>& items, double before) {
  return static_cast<std::size_t>(
      std::partition_point(items.begin(), items.end(), [before](const T& x) { return x.t < before; }) -
      items.begin());
}

}  // namespace

Recorder::Recorder(int robots, double trajectory_rate, LogSink* sink)
    : robots_(robots), period_(1.0 / trajectory_rate), sink_(sink) {
  assert(trajectory_rate > 0.0);
}

void Recorder::add_event(SimEvent event) {
  if (event.t < flushed_before_) {
    throw std::logic_error("simulator: an event at t = " + std::to_string(event.t) +
                           " s came after the log was written up to t = " +
                           std::to_string(flushed_before_) + " s");
  }
  requests_.push_back(event.t);
  pending_events_.push_back(std::move(event));
}

void Recorder::note_load_change(double t, int robot, int delta) {
  changes_.push_back({t, robot, delta});
}

double Recorder::next_trajectory_time() const {
  // k * period rather than a running sum, so that sample times do not drift.
  return static_cast<double>(next_k_) * period_;
}

bool Recorder::sample_due(double t) const {
  if (next_trajectory_time() <= t) return true;
  for (double r : requests_) {
    if (r <= t) return true;
  }
  return false;
}

PoseSample Recorder::sample_at(double t, const PoseWindow& w) const {
  PoseSample s;
  s.t = t;
  s.pos.resize(static_cast<std::size_t>(robots_));
  const double span = w.t1 - w.t0;
  double f = span > 0.0 ? (t - w.t0) / span : 1.0;
  f = std::clamp(f, 0.0, 1.0);
  for (int r = 0; r < robots_; ++r) {
    const Vec2 a = (*w.before)[r];
    const Vec2 b = (*w.after)[r];
    s.pos[r] = f >= 1.0 ? b : lerp(a, b, f);
  }
  s.load = *w.loads;
  // Undo the load changes that happen after t.
  for (const LoadChange& c : changes_) {
    if (c.t > t) s.load[c.robot] -= c.delta;
  }
  return s;
}

void Recorder::emit(const PoseWindow& window, bool include_end) {
  const double bound = window.t1;
  auto due = [&](double t) { return include_end ? t <= bound : t < bound; };
  std::vector<double> times;
  std::vector<double> later;
  for (double r : requests_) (due(r) ? times : later).push_back(r);
  requests_ = std::move(later);
  while (due(next_trajectory_time())) {
    times.push_back(next_trajectory_time());
    ++next_k_;
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  for (double t : times) {
    if (t == emitted_until_) continue;  // one sample per instant
    pending_poses_.push_back(sample_at(t, window));
    emitted_until_ = std::max(emitted_until_, t);
  }
  // Changes up to the emitted time are part of every later sample's load already.
  const double done = emitted_until_;
  std::erase_if(changes_, [done](const LoadChange& c) { return c.t <= done; });
}

void Recorder::flush(double before) {
  sort_by_time(&pending_events_);
  sort_by_time(&pending_poses_);
  const std::size_t ne = count_before(pending_events_, before);
  const std::size_t np = count_before(pending_poses_, before);
  // Merge by time; at equal times events come first, as a pose sample at an event's time shows
  // the state after it.
  std::size_t e = 0;
  std::size_t p = 0;
  while (e < ne || p < np) {
    if (p == np || (e < ne && pending_events_[e].t <= pending_poses_[p].t)) {
      if (sink_ != nullptr) sink_->event(pending_events_[e]);
      events_.push_back(std::move(pending_events_[e++]));
    } else if (sink_ != nullptr) {
      sink_->poses(pending_poses_[p++]);
    } else {
      poses_.push_back(std::move(pending_poses_[p++]));
    }
  }
  pending_events_.erase(pending_events_.begin(), pending_events_.begin() + static_cast<long>(ne));
  pending_poses_.erase(pending_poses_.begin(), pending_poses_.begin() + static_cast<long>(np));
  flushed_before_ = std::max(flushed_before_, before);
}

void Recorder::flush_all() { flush(std::numeric_limits<double>::infinity()); }

std::vector<SimEvent> Recorder::take_events() { return std::move(events_); }

std::vector<PoseSample> Recorder::take_poses() { return std::move(poses_); }

}  // namespace relayfleet::sim
