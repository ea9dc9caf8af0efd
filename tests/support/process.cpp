#include "tests/support/process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <thread>

namespace relayfleet::testing {

pid_t spawn(const std::vector<std::string>& argv, const std::string& err,
            const std::function<void()>& in_child) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (::chdir(RELAYFLEET_SOURCE_DIR) != 0) ::_exit(126);
    if (in_child) in_child();
    std::FILE* f = std::freopen(err.c_str(), "w", stderr);
    if (f == nullptr) ::_exit(126);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void wait_until(const std::function<bool()>& done) {
  for (int i = 0; i < 12000 && !done(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(done());
}

}  // namespace relayfleet::testing
