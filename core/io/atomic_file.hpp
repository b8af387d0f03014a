#pragma once
// Atomic writing: a temporary file in the same folder, then rename, so that no reader ever sees
// half a file and a failed write leaves the old file (or none) in place.

#include <filesystem>
#include <string>

namespace wmr {

/// Writes content to file atomically. Throws std::runtime_error "FILE: cannot write (reason)"
/// and leaves no temporary file behind on failure. A FILE.tmp-PID that a writer killed midway
/// left is removed by a later write of the same file, once it has been idle for ten minutes and
/// its PID is no longer a process (as this process's PID namespace sees it).
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);

}  // namespace wmr
