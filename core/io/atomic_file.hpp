#pragma once
// Atomic writing: a temporary file in the same folder, then rename, so that no reader ever sees
// half a file and a failed write leaves the old file (or none) in place.

#include <filesystem>
#include <string>

namespace wmr {

/// Writes content to file atomically. Throws std::runtime_error "FILE: cannot write (reason)"
/// and leaves no temporary file behind on failure. A FILE.tmp-PID that a writer killed midway
/// left (its PID no longer running) is removed on the next write of the same file.
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);

}  // namespace wmr
