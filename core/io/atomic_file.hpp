#pragma once
// Atomic writing: a temporary file in the same folder, then rename, so that no reader ever sees
// half a file and a failed write leaves the old file (or none) in place.

#include <filesystem>
#include <string>

namespace wmr {

/// Writes content to file atomically. Throws std::runtime_error "FILE: cannot write (reason)"
/// and leaves no temporary file behind on failure.
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);

}  // namespace wmr
