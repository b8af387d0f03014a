#pragma once
// A thread starts with a copy of its creator's registers. When the creator last ran 256- or 512-bit
// vector code without clearing the upper halves afterwards (Qt's and Mesa's drawing code on the
// GUI thread do), the new thread inherits that "dirty upper" state, and on recent Intel cores
// every SSE instruction of ours then pays for it until the state is cleared. Measured: the
// window's second PSO run took 5 s instead of 0.7 s, with the same 2 500 simulations
// (tests/benchmarks/README.md). The simulator clears the state when a run starts.

namespace wmr {

/// Clears the upper halves of the vector registers (vzeroupper) where the CPU has AVX; does
/// nothing elsewhere. Safe at any function boundary: the ABI keeps nothing live in them there.
void clearUpperVectorState() noexcept;

}  // namespace wmr
