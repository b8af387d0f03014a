#pragma once
// Developer assumptions, as opposed to user errors: WMR_DEMAND(condition) is always on (also in
// Release builds) and throws std::logic_error naming the file, the line and the condition, so a
// broken invariant is a clear failure and never silent undefined behaviour. Bad user input is
// reported by the checks of value_check.hpp instead, naming the field and the value.

#include <stdexcept>
#include <string>

namespace wmr::internal {
[[noreturn]] inline void demandFailed(const char* condition, const char* file, int line) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": internal check failed: " + condition);
}
}  // namespace wmr::internal

#define WMR_DEMAND(condition) \
  ((condition) ? static_cast<void>(0) : ::wmr::internal::demandFailed(#condition, __FILE__, __LINE__))
