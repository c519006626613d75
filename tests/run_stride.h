#pragma once
// Runs the built `stride` executable (STRIDE_EXE) with arguments, for the tests of the command line.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace test {

struct StrideResult {
  int code = -1;
  std::string output;  ///< stdout and stderr
};

/// `stride ARGS` through the shell; its exit code (-1 when it did not exit) and everything it printed.
inline StrideResult runStride(const std::string& args) {
  const std::string cmd = std::string("'") + STRIDE_EXE + "' " + args + " 2>&1";
  StrideResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace test
