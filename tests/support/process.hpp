#pragma once
// Child processes for the tests that run the relayfleet executable and stop it on purpose.

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace relayfleet::testing {

/// Starts `argv` in the source folder with stderr into `err`; `in_child` runs after the fork.
pid_t spawn(const std::vector<std::string>& argv, const std::string& err,
            const std::function<void()>& in_child = {});

/// Exit code of the child, 128 + N when signal N killed it.
int wait_exit(pid_t pid);

/// Polls until `done` holds (at most a minute: a safety net, not a speed target).
void wait_until(const std::function<bool()>& done);

}  // namespace relayfleet::testing
