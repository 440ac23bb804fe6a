// Replaced global operator new / delete with a switchable counter. In a file of its own so the
// compiler does not inline the malloc / free pair into callers (GCC then misreports
// -Wmismatched-new-delete).
#include "tests/rl/alloc_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> gCounting{false};
std::atomic<long> gAllocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (gCounting.load(std::memory_order_relaxed)) gAllocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace rl::test {

void startCountingAllocations() {
  gAllocations = 0;
  gCounting = true;
}

long stopCountingAllocations() {
  gCounting = false;
  return gAllocations.load();
}

}  // namespace rl::test
