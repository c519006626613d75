#pragma once
// The one way stride writes a file: into a temporary file in the target's folder, fsync, rename over the target,
// fsync the folder. A reader sees either the old file or the complete new one, never a half-written one.
#include <cstdint>
#include <functional>
#include <string>

namespace stride {

/// Writes `content` to `path` atomically. Throws std::runtime_error naming the path on failure; on failure the
/// target is untouched and no temporary file is left behind.
void writeFileAtomic(const std::string& path, const std::string& content);

/// Same, for writers that produce their output into a file themselves (encoders, image writers): `produce` is
/// called with the temporary path and must write the complete file there.
void writeFileAtomicWith(const std::string& path, const std::function<void(const std::string& tmp_path)>& produce);

/// Checks before long work that `path` can be written: creates and removes a temporary file beside it. Throws
/// InputError(path, "", reason) naming the problem (no such folder, permission denied, ...). Empty path: no check.
void checkWritable(const std::string& path);

/// Reads a whole file; throws InputError(path, "", reason) if it cannot be read, or if it holds more than
/// `max_bytes` bytes (the message names the limit, `limit_name`), found before reading more than that.
std::string readFile(const std::string& path, std::uintmax_t max_bytes = UINTMAX_MAX, const char* limit_name = "");

}  // namespace stride
