#pragma once
// A recorded trajectory as CSV (docs/model.md §13): one sample a row, "t,x,y" or "t,x,y,theta"
// (seconds, metres, radians), comma-separated; or under a header row naming the columns, which
// may be anywhere among others (t or t_s or time, x or x_m, y or y_m, theta or theta_rad): this
// program's own time series CSV is a recording too. Lines starting with '#' and blank lines are
// skipped. Times must increase strictly; every value read must be a finite number. theta, when
// given, is checked but not used: the reference's heading is the smoothed path's tangent.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "trajectory/trajectory_type.hpp"

namespace wmr {

inline constexpr std::uintmax_t kMaxRecordedCsvBytes = 64u << 20;  ///< 64 MiB
inline constexpr std::size_t kMaxRecordedSamples = 100000;

/// Throws std::invalid_argument "NAME: row N: …" (N counts the file's lines from 1), or
/// "NAME: …" for a file that cannot be read, is too big, or has fewer than 6 samples.
std::vector<PathPoint> parseRecordedCsv(std::string_view text, const std::string& name);
/// The file's text through parseRecordedCsv; `name` is how messages call the file.
std::vector<PathPoint> readRecordedCsv(const std::filesystem::path& file, const std::string& name);

}  // namespace wmr
