#pragma once
// Atomic writing: a temporary file in the same folder, then rename, so that no reader ever sees
// half a file and a failed write leaves the old file (or none) in place.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace wmr {

/// Writes content to file atomically. Throws std::runtime_error "FILE: cannot write (reason)"
/// and leaves no temporary file behind on failure. A FILE.tmp-PID that a writer killed midway
/// left is removed by a later write of the same file, once it has been idle for ten minutes and
/// its PID is no longer a process (as this process's PID namespace sees it).
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);

/// The PID a temporary's NAME ends in after PREFIX ("report.csv.tmp-" + "4242"), the way the
/// writers here name them; none for another name, a leading zero (getpid() writes none) or this
/// process's own PID.
std::optional<long> leftoverPid(std::string_view name, std::string_view prefix);

/// True when a temporary written by PID, last touched at NEWEST, was left by a killed writer: idle
/// for ten minutes and PID no longer a process (a writer in another PID namespace, or on another
/// host of a network file system, looks dead to kill(), but does not leave its work idle that long).
bool leftByAKilledWriter(long pid, std::filesystem::file_time_type newest);

}  // namespace wmr
