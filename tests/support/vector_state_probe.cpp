#include "support/vector_state_probe.hpp"

#if defined(__x86_64__)
#include <cpuid.h>

#include <cstdint>

// Top-level assembly, so that no compiler adds the vzeroupper it would add after an AVX function.
extern "C" void wmr_test_dirty_upper_vector_state();
asm(".pushsection .text\n"
    ".globl wmr_test_dirty_upper_vector_state\n"
    ".type wmr_test_dirty_upper_vector_state, @function\n"
    "wmr_test_dirty_upper_vector_state:\n"
    "  vcmptrueps %ymm8, %ymm8, %ymm8\n"
    "  ret\n"
    ".size wmr_test_dirty_upper_vector_state, .-wmr_test_dirty_upper_vector_state\n"
    ".popsection\n");
#endif

namespace wmr::testing {

#if defined(__x86_64__)

bool dirtyUpperVectorState() {
  if (!__builtin_cpu_supports("avx")) return false;
  wmr_test_dirty_upper_vector_state();
  return true;
}

std::optional<bool> upperVectorStateInUse() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__builtin_cpu_supports("avx") || !__get_cpuid_count(0xd, 1, &a, &b, &c, &d) || !(a & (1u << 2)))
    return std::nullopt;  // no XGETBV with ECX = 1
  std::uint32_t lo = 0, hi = 0;
  asm volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(1));
  return (lo & (1u << 2)) != 0;  // bit 2: the AVX (upper 128 bits) state is in use
}

#else

bool dirtyUpperVectorState() { return false; }
std::optional<bool> upperVectorStateInUse() { return std::nullopt; }

#endif

}  // namespace wmr::testing
