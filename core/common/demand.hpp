#pragma once
// Developer assumptions, as opposed to user errors: WMR_DEMAND(condition) is always on (also in
// Release builds) and throws wmr::InternalError naming the file, the line and the condition, so a
// broken invariant is a clear failure and never silent undefined behaviour. Bad user input is
// reported by the checks of value_check.hpp instead (std::invalid_argument), naming the field and
// the value. Where a failure reaches the user, failureText() tells the two apart: an internal
// error is shown as a bug of this program, never as a mistake of the user's (and the command
// line exits 70, not 2).

#include <stdexcept>
#include <string>

namespace wmr {
/// A broken invariant of this program (WMR_DEMAND). Not a std::invalid_argument: no handler of
/// bad input takes it for one.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};
inline bool isInternalError(const std::exception& e) { return dynamic_cast<const InternalError*>(&e) != nullptr; }
/// What a user is shown of a failure: e.what(), or for an internal error "internal error (a bug of
/// WMR Tuner, please report it): FILE:LINE: internal check failed: CONDITION".
inline std::string failureText(const std::exception& e) {
  if (isInternalError(e)) return std::string("internal error (a bug of WMR Tuner, please report it): ") + e.what();
  return e.what();
}
}  // namespace wmr

namespace wmr::internal {
[[noreturn]] inline void demandFailed(const char* condition, const char* file, int line) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": internal check failed: " + condition);
}
}  // namespace wmr::internal

#define WMR_DEMAND(condition) \
  ((condition) ? static_cast<void>(0) : ::wmr::internal::demandFailed(#condition, __FILE__, __LINE__))
