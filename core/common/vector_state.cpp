#include "common/vector_state.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace wmr {

#if defined(__x86_64__) || defined(__i386__)

namespace {

__attribute__((target("avx"))) void zeroUpperHalves() noexcept { _mm256_zeroupper(); }

}  // namespace

void clearUpperVectorState() noexcept {
  static const bool has_avx = __builtin_cpu_supports("avx");
  if (has_avx) zeroUpperHalves();
}

#else

void clearUpperVectorState() noexcept {}

#endif

}  // namespace wmr
