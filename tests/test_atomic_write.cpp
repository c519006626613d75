// No lost data (docs/RELIABILITY.md): a child process rewrites a large file through writeFileAtomic over and over
// and is killed with SIGKILL at random moments; the target must always be one complete version, never a partial
// one. A control run with a plain (non-atomic) writer shows the check does catch partial files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <thread>

#include "planner/core/atomic_file.h"

namespace stride {
namespace {

namespace fs = std::filesystem;

constexpr size_t kBaseSize = 4u << 20;  // 4 MiB, plus 4 KiB per version

/// Version k: a header line naming k, then a body of one repeated character; every version has its own size.
std::string version(int k) {
  std::string header = "version " + std::to_string(k) + "\n";
  return header + std::string(kBaseSize + 4096u * static_cast<size_t>(k % 97), static_cast<char>('A' + k % 26));
}

/// Whether `content` is exactly one complete version.
bool isCompleteVersion(const std::string& content, int* k_out) {
  int k = -1;
  if (std::sscanf(content.c_str(), "version %d\n", &k) != 1 || k < 0) return false;
  *k_out = k;
  return content == version(k);
}

std::string slurpFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A non-atomic writer that takes its time (16 chunks, 2 ms apart), so that a kill lands in the middle of a write:
// the control must see a partial file whatever the machine's speed.
void slowPlainWrite(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const size_t chunk = content.size() / 16 + 1;
  for (size_t off = 0; off < content.size(); off += chunk) {
    out.write(content.data() + off, static_cast<std::streamsize>(std::min(chunk, content.size() - off)));
    out.flush();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

struct KillRun {
  int complete = 0, partial = 0, killed_mid_run = 0, temp_files_left = 0, not_started = 0;
  std::vector<int> versions_seen;
};

/// `iterations` times: write version 0, fork a child that writes versions 1, 2, ... with `writer`, SIGKILL it after a
/// random delay, then classify the target.
KillRun killWhileWriting(const std::function<void(const std::string&, const std::string&)>& writer, int iterations,
                         unsigned seed) {
  const fs::path dir = fs::temp_directory_path() / ("stride-atomic-" + std::to_string(::getpid()) + "-" +
                                                    std::to_string(seed));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "big.out").string();
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> delay_us(1000, 60000);
  KillRun r;
  for (int it = 0; it < iterations; ++it) {
    writeFileAtomic(target, version(0));
    const pid_t pid = ::fork();
    if (pid == 0) {
      for (int k = 1; k < 1000; ++k) writer(target, version(k));
      ::_exit(0);
    }
    if (pid < 0) {
      ADD_FAILURE() << "fork failed";
      break;
    }
    // Wait (at most 5 s) until the child has begun writing — a temporary file appeared or the target changed
    // size — so that a loaded machine that is slow to schedule the child cannot make the kill land before it.
    const auto start = std::chrono::steady_clock::now();
    const size_t old_size = version(0).size();
    auto begun = [&] {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().filename() != "big.out") return true;
      auto size = fs::file_size(target, ec);
      return !ec && size != old_size;
    };
    while (!begun() && std::chrono::steady_clock::now() - start < std::chrono::seconds(5))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    const bool started = begun();
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!started) {  // the child never got to write within 5 s (an overloaded machine): this kill tests nothing
      ++r.not_started;
      continue;
    }
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ++r.killed_mid_run;
    int k = -1;
    if (isCompleteVersion(slurpFile(target), &k)) {
      ++r.complete;
      r.versions_seen.push_back(k);
    } else {
      ++r.partial;
    }
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename() != "big.out") {
        ++r.temp_files_left;
        fs::remove(e.path());
      }
  }
  fs::remove_all(dir);
  return r;
}

TEST(NoLostData, SigkillDuringWriteFileAtomicNeverLeavesAPartialTarget) {
  KillRun r = killWhileWriting(writeFileAtomic, 12, 7);
  EXPECT_EQ(r.partial, 0);
  EXPECT_EQ(r.complete + r.not_started, 12);
  EXPECT_GE(r.killed_mid_run, 10) << "the child finished before it was killed: the test did not test anything";
  // For information: which versions survived (old = 0, newer ones when a rename completed before the kill).
  std::string seen;
  for (int k : r.versions_seen) seen += std::to_string(k) + " ";
  std::printf("[ atomic ] versions found after SIGKILL: %s; temporary files left: %d of 12 kills\n", seen.c_str(),
              r.temp_files_left);
}

TEST(NoLostData, ControlAPlainWriteIsCaughtAsPartial) {
  // The same harness with a non-atomic writer: SIGKILL in the middle leaves a truncated file, which must be seen.
  KillRun r = killWhileWriting(slowPlainWrite, 16, 11);
  EXPECT_GE(r.partial, 1) << "the harness did not detect a partial write by a non-atomic writer (" << r.complete
                          << " complete, " << r.not_started << " kills before the child wrote)";
}

}  // namespace
}  // namespace stride
