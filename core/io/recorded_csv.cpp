#include "io/recorded_csv.hpp"

#include <cerrno>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "common/value_check.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

namespace {

constexpr std::size_t kMinSamples = 6;  // a quintic spline's fewest (recordedType's min_points)
const char* const kColumns[] = {"t", "x", "y", "theta"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

constexpr std::size_t kMaxColumns = 64;  // this program's own time series has 19 (27 with a plant)

/// The line's fields; more than kMaxColumns: only as many + 1 (the caller refuses the row), so
/// that a line of commas cannot take memory by the field.
std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (std::size_t comma = line.find(','); comma != std::string_view::npos && fields.size() <= kMaxColumns;
       comma = line.find(',', start)) {
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
  if (fields.size() <= kMaxColumns) fields.push_back(trim(line.substr(start)));
  return fields;
}

bool parseNumber(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && text.front() == '-') return false;  // "+-1"
  }
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

bool isColumn(std::string_view field, std::size_t column) {
  std::string name(field);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  static const std::vector<std::vector<std::string>> names = {
      {"t", "t_s", "time", "time_s"}, {"x", "x_m"}, {"y", "y_m"}, {"theta", "theta_rad"}};
  return std::find(names[column].begin(), names[column].end(), name) != names[column].end();
}

std::string quoted(std::string_view text) { return quotedText(text); }

}  // namespace

std::vector<PathPoint> parseRecordedCsv(std::string_view text, const std::string& name) {
  std::vector<PathPoint> samples;
  std::size_t width = 0;              // values a row has, once the header or the first row is read
  std::size_t column[4] = {0, 1, 2, 3};  // where t, x, y and theta are in a row
  bool has_theta = false;
  std::size_t row = 0, previous_row = 0;
  const auto fail = [&](const std::string& what) -> void {
    throw std::invalid_argument(name + ": row " + std::to_string(row) + ": " + what);
  };
  std::size_t start = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a UTF-8 byte order mark (Excel's "CSV UTF-8")
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(start, end - start));
    start = end + 1;
    ++row;
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = split(line);
    if (fields.size() > kMaxColumns) fail("expected at most " + std::to_string(kMaxColumns) + " values, got more");
    double first = 0.0;
    if (width == 0 && !parseNumber(fields[0], first)) {
      // A header: the columns t, x, y (and theta) by name, anywhere among others (this program's
      // own time series CSV is a recording too).
      bool found[4] = {false, false, false, false};
      for (std::size_t c = 0; c < fields.size(); ++c)
        for (std::size_t k = 0; k < 4; ++k)
          if (!found[k] && isColumn(fields[c], k)) {
            found[k] = true;
            column[k] = c;
          }
      if (!found[0] || !found[1] || !found[2])
        fail("expected a header naming the columns t, x and y (and theta), or a first sample, got " + quoted(line));
      has_theta = found[3];
      width = fields.size();
      continue;
    }
    if (width == 0) {
      if (fields.size() != 3 && fields.size() != 4)
        fail("expected 3 values (t, x, y) or 4 (t, x, y, theta), got " + std::to_string(fields.size()));
      width = fields.size();
      has_theta = width == 4;
    }
    if (fields.size() != width)
      fail("expected " + std::to_string(width) + " values like the rows above, got " + std::to_string(fields.size()));
    double v[4] = {};
    for (std::size_t k = 0; k < (has_theta ? 4u : 3u); ++k) {
      const std::string_view field = fields[column[k]];
      if (!parseNumber(field, v[k])) fail(std::string("column ") + kColumns[k] + ": expected a number, got " + quoted(field));
      if (!std::isfinite(v[k]))
        fail(std::string("column ") + kColumns[k] + ": expected a finite number, got " + quoted(field));
      if (k > 0 && std::abs(v[k]) > kMaxPathCoordinate)  // the scenario's bounds, told with the row
        fail(std::string("column ") + kColumns[k] + ": expected a number within ±1e6, got " + quoted(field));
      if (k == 0 && !samples.empty() && v[0] - samples.front().t > kMaxPathCoordinate)
        fail("column t: expected a time within 1e6 s of the first row's " + formatNumber(samples.front().t) + " s, got " +
             quoted(field));
    }
    if (!samples.empty()) {
      const double before = samples.back().t;
      if (v[0] == before)
        fail("t = " + formatNumber(v[0]) + " s repeats row " + std::to_string(previous_row) + "'s time");
      if (v[0] < before)
        fail("t = " + formatNumber(v[0]) + " s is before row " + std::to_string(previous_row) + "'s " +
             formatNumber(before) + " s (the samples must be in time order)");
    }
    if (samples.size() == kMaxRecordedSamples)
      fail("more than " + std::to_string(kMaxRecordedSamples) + " samples (thin the recording first)");
    samples.push_back({v[0], v[1], v[2]});
    previous_row = row;
  }
  if (samples.size() < kMinSamples)
    throw std::invalid_argument(name + ": expected at least " + std::to_string(kMinSamples) + " samples, got " +
                                std::to_string(samples.size()));
  return samples;
}

std::vector<PathPoint> readRecordedCsv(const std::filesystem::path& file, const std::string& name) {
  // A regular file only (a FIFO would block, /dev/zero would never end), and no more than the
  // limit even if it grows while it is read.
  std::error_code ec;
  const std::string shown = shortened(file.string());
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::is_regular_file(status))
    throw std::invalid_argument(name + ": cannot open the recorded trajectory (" + shown + ": " +
                                (ec ? ec.message() : std::string("not a plain file")) + ")");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw std::invalid_argument(name + ": cannot open the recorded trajectory (" + shown + ": " + ec.message() + ")");
  if (size > kMaxRecordedCsvBytes)
    throw std::invalid_argument(name + ": the recorded trajectory is " + std::to_string(size) + " bytes, more than " +
                                std::to_string(kMaxRecordedCsvBytes));
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::invalid_argument(name + ": cannot open the recorded trajectory (" + shown + ": " + systemReason(errno) + ")");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parseRecordedCsv(text, name);
}

}  // namespace wmr
