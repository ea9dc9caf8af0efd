#pragma once
// The InputError a piece of code throws, for tests of bad input.

#include <functional>

#include <catch2/catch.hpp>

#include "planner/core/error.hpp"

namespace relayfleet::testing {

/// The InputError that `f` throws; fails the test when it throws nothing.
inline InputError input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("expected an InputError");
  return InputError({}, "");
}

}  // namespace relayfleet::testing
