// Runs a shell command as a user would, capturing its exit code and its output.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace mmc::testing {

struct ShellOutput {
  int code;
  std::string text;  // stdout and stderr
};

inline ShellOutput RunShell(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string text;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p)) text += buf.data();
  const int status = pclose(p);
  return {WEXITSTATUS(status), text};
}

}  // namespace mmc::testing
