#include "planner/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "planner/core/input_error.h"

namespace stride {
namespace {

std::string folderOf(const std::string& path) {
  auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string tempPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(++counter);
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("cannot write " + path + ": " + what);
}

void fsyncPath(const std::string& p, int flags) {
  int fd = ::open(p.c_str(), flags);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void commit(const std::string& tmp, const std::string& path) {
  fsyncPath(tmp, O_RDONLY);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, err);
  }
  fsyncPath(folderOf(path), O_RDONLY | O_DIRECTORY);
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::string& content) {
  writeFileAtomicWith(path, [&](const std::string& tmp) {
    int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) fail(path, std::strerror(errno));
    size_t done = 0;
    while (done < content.size()) {
      ssize_t n = ::write(fd, content.data() + done, content.size() - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        std::string err = std::strerror(errno);
        ::close(fd);
        fail(path, err);
      }
      done += static_cast<size_t>(n);
    }
    if (::close(fd) != 0) fail(path, std::strerror(errno));
  });
}

void writeFileAtomicWith(const std::string& path, const std::function<void(const std::string& tmp_path)>& produce) {
  const std::string tmp = tempPathFor(path);
  try {
    produce(tmp);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  commit(tmp, path);
}

void checkWritable(const std::string& path) {
  if (path.empty()) return;
  const std::string tmp = tempPathFor(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) throw InputError(path, "", std::string("cannot write here: ") + std::strerror(errno));
  ::close(fd);
  ::unlink(tmp.c_str());
}

std::string readFile(const std::string& path, std::uintmax_t max_bytes, const char* limit_name) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open file: ") + std::strerror(errno));
  // Read in blocks rather than asking the file's size, so that pipes and growing files are bounded too.
  std::string out;
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    out.append(block, static_cast<size_t>(in.gcount()));
    if (out.size() > max_bytes)
      throw InputError(path, "", "the file has more than " + std::to_string(max_bytes) + " bytes, the limit " +
                                     limit_name);
  }
  if (in.bad()) throw InputError(path, "", "read error");
  return out;
}

}  // namespace stride
