#include "tools/relayfleet/plan_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <utility>

#include "tools/study/text.hpp"

namespace relayfleet::cli {
namespace {

using study::fixed;

constexpr double kQuietSeconds = 2.0;              // s: quicker plans show nothing
constexpr std::chrono::milliseconds kRedraw{250};  // four redraws a second
constexpr const char* kClearLine = "\r\033[K";

// s: RELAYFLEET_PROGRESS_AFTER when it is a number >= 0, else kQuietSeconds. The tests set it to
// 0 so that the line shows however quickly the machine plans (docs/budgets.md).
double quiet_seconds() {
  const char* text = std::getenv("RELAYFLEET_PROGRESS_AFTER");
  if (text == nullptr || *text == '\0') return kQuietSeconds;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  return *end == '\0' && seconds >= 0.0 ? seconds : kQuietSeconds;
}

}  // namespace

PlanProgress::PlanProgress(std::string label, double time_limit, bool enabled, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      time_limit_(time_limit),
      quiet_seconds_(quiet_seconds()),
      start_(std::chrono::steady_clock::now()) {
  if (enabled) drawer_ = std::thread([this] { run(); });
}

PlanProgress::~PlanProgress() { stop(); }

bool PlanProgress::terminal() { return ::isatty(STDERR_FILENO) != 0; }

SearchClock::Callback PlanProgress::callback() {
  if (!drawer_.joinable()) return {};
  return [this](const SearchProgress& p) {
    const std::lock_guard<std::mutex> lock(mutex_);
    latest_ = p;
  };
}

void PlanProgress::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, kRedraw, [this] { return stopping_; })) {
    SearchProgress p = latest_;
    p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    p.limit = time_limit_;
    if (p.elapsed < quiet_seconds_) continue;
    drawn_ = true;
    std::cerr << kClearLine << progress_text(label_, p, unit_) << std::flush;
  }
}

void PlanProgress::stop() {
  if (!drawer_.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  drawer_.join();
}

bool PlanProgress::reset() {
  stop();
  if (!drawn_ || reset_) return false;
  reset_ = true;
  std::cerr << kClearLine << label_ << std::flush;
  return true;
}

std::string budget_text(const PlanBudget& b) {
  const std::string limit = study::trimmed(b.time_limit, 3) + " s time limit";
  if (b.stopped == "time_limit") return ", stopped at its " + limit;
  if (b.stopped == "converged") {
    return b.time_limit > 0.0 ? ", converged within its " + limit : ", converged (no time limit)";
  }
  return "";
}

std::string progress_text(const std::string& label, const SearchProgress& p,
                          const std::string& unit) {
  std::string text = label;
  if (!p.stage.empty()) text += " (" + p.stage + ")";
  if (p.best_cost > 0.0) text += ", best " + fixed(p.best_cost, 1) + unit;
  text += ", " + fixed(p.elapsed, 1) + " s";
  if (p.limit > 0.0) text += ", " + fixed(std::max(0.0, p.limit - p.elapsed), 1) + " s left";
  return text;
}

}  // namespace relayfleet::cli
