#pragma once

// For tests that run a built binary as a user would (header-only; not part of any library).

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace vnect::testing {

struct CommandResult {
  int exit_code = -1;  // -1 when the command could not be started or was killed by a signal.
  std::string output;  // stdout and stderr together.
};

// Runs `command` through the shell with stderr merged into stdout.
inline CommandResult RunCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace vnect::testing
