// Counts heap allocations through the global operator new of the rl representation tests, to
// check that per-step code does not allocate. Replaces operator new / delete in that binary.
#pragma once

namespace rl::test {

/// Starts counting allocations from zero.
void startCountingAllocations();
/// Stops counting and returns the number of allocations since the start.
long stopCountingAllocations();

}  // namespace rl::test
