#pragma once
// A run's output folder, written whole: the run's files are built in a hidden sibling folder and
// then swapped in, so that after any exit (success, an error, SIGTERM, SIGKILL, a power cut after
// the fsyncs) the folder holds either the earlier run's set of files or this run's set, never a
// mix of the two and never a half-written file.
//
// A folder is taken only when it is absent, empty, or holds nothing but a run of this program
// (the manifest below names its files; a folder from before manifests holds only report or
// compare files by their extensions). Anything else, a user's own file or a sub-folder, is
// refused before the run, since the swap replaces the folder whole.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wmr {

/// The file in a run's folder that lists the run's files, one name a line after its first line.
inline constexpr const char* kRunManifestName = ".wmr-tuner-run";

/// The folder `out_dir` as it will be written: absolute, normalised, without a trailing slash.
/// Throws std::invalid_argument "--out: …" (naming the folder, the entry and why) when the folder
/// cannot be taken: a file in its place, an entry that no run wrote, the current folder or one
/// that holds it, or an ancestor that cannot be written (with the system's reason). Creates nothing.
std::filesystem::path checkOutputFolder(const std::filesystem::path& out_dir);

/// Writes `files` (name inside the folder, content; the names plain file names) as the folder's
/// whole content. Throws std::runtime_error "NAME: cannot write (reason)" or std::invalid_argument
/// from checkOutputFolder; on any throw the folder is as it was and no temporary is left.
/// Staging siblings that a killed run left (".NAME.wmr-new-PID", ".NAME.wmr-old-PID": at most one
/// run's files each) are removed by the next write into the same folder once their process is
/// gone and they have been idle for ten minutes.
void writeOutputFolder(const std::filesystem::path& out_dir,
                       const std::vector<std::pair<std::string, std::string>>& files);

/// From any thread (a signal's watcher): waits for the file operation in progress (at most one
/// 1 MiB chunk), then removes every temporary of the folder writes in progress and makes any later
/// write fail. After a swap only the earlier set's remains are removed: the new set stays.
/// The process is to exit right after it.
void abandonOutputWrites() noexcept;

/// The name of the staging siblings of `folder` for the process `pid`: kind is "new" or "old".
std::filesystem::path stagingSibling(const std::filesystem::path& folder, const char* kind, long pid);

}  // namespace wmr
