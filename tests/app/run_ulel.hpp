#pragma once
// Runs the `ulel` executable with arguments and captures stdout, stderr and the exit code.
#include <string>
#include <vector>

namespace ulel::test {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

[[nodiscard]] ProcessResult runUlel(const std::vector<std::string>& args);

/// Starts `ulel` in the background (stdout and stderr to /dev/null); returns its pid.
[[nodiscard]] int spawnUlel(const std::vector<std::string>& args);

}  // namespace ulel::test
