#pragma once
// Test support for core/common/vector_state.hpp: dirty the upper halves of the vector registers
// as Qt's and Mesa's drawing code leave the GUI thread, and read whether they are dirty.

#include <optional>

namespace wmr::testing {

/// Writes 256 bits to ymm8 and leaves them there (no vzeroupper). False where the CPU has no AVX.
bool dirtyUpperVectorState();

/// Whether the upper halves hold non-zero state (XINUSE bit 2, read by XGETBV with ECX = 1);
/// nullopt where the CPU cannot say.
std::optional<bool> upperVectorStateInUse();

}  // namespace wmr::testing
