#include "tools/relayfleet/plan_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <utility>

#include "tools/study/text.hpp"

namespace relayfleet::cli {
namespace {

using study::fixed;

constexpr double kQuietSeconds = 2.0;     // plans quicker than this show nothing
constexpr double kRedrawSeconds = 0.25;   // at most 4 redraws a second
constexpr const char* kClearLine = "\r\033[K";

}  // namespace

PlanProgress::PlanProgress(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled) {}

bool PlanProgress::terminal() { return ::isatty(STDERR_FILENO) != 0; }

SearchClock::Callback PlanProgress::callback() {
  if (!enabled_) return {};
  return [this](const SearchProgress& p) { draw(p); };
}

void PlanProgress::draw(const SearchProgress& p) {
  if (p.elapsed < kQuietSeconds) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && std::chrono::duration<double>(now - last_).count() < kRedrawSeconds) return;
  last_ = now;
  drawn_ = true;
  std::cerr << kClearLine << progress_text(label_, p) << std::flush;
}

bool PlanProgress::reset() {
  if (!drawn_) return false;
  std::cerr << kClearLine << label_ << std::flush;
  drawn_ = false;
  return true;
}

std::string budget_text(const PlanBudget& b) {
  const std::string limit = param_text(b.time_limit) + " s time limit";
  if (b.stopped == "time_limit") return ", stopped at its " + limit;
  if (b.stopped == "converged") {
    return b.time_limit > 0.0 ? ", converged within its " + limit : ", converged (no time limit)";
  }
  return "";
}

std::string progress_text(const std::string& label, const SearchProgress& p) {
  std::string text = label + " (" + p.stage + ")";
  if (p.best_cost > 0.0) text += ", best " + fixed(p.best_cost, 1) + " m";
  text += ", " + fixed(p.elapsed, 1) + " s";
  if (p.limit > 0.0) text += ", " + fixed(std::max(0.0, p.limit - p.elapsed), 1) + " s left";
  return text;
}

}  // namespace relayfleet::cli
