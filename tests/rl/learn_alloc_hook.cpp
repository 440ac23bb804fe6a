// Counting replacement of the global operator new for rl_learn_tests, in a file of its own so
// the compiler cannot inline the malloc / free pair into callers.
#include <atomic>
#include <cstdlib>
#include <new>

namespace rl::test {
/// Number of operator new calls since the program started.
std::atomic<long> learnAllocations{0};
}  // namespace rl::test

void* operator new(std::size_t size) {
  rl::test::learnAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
