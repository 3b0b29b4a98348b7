// Replaces the global operator new/delete of a test program with malloc/free plus a count
// (see allocation_counter.h). An OBJECT library, so that linking it always replaces them.
#include <atomic>
#include <cstdlib>
#include <new>

#include "support/allocation_counter.h"

namespace {
std::atomic<std::uint64_t> g_allocations{0}, g_counted{0};
thread_local bool t_counting = false;
}  // namespace

namespace mocap::test {
std::uint64_t allocations() {
  return g_allocations.load(std::memory_order_relaxed);
}
void count_this_thread(bool on) {
  t_counting = on;
}
std::uint64_t counted_allocations() {
  return g_counted.load(std::memory_order_relaxed);
}
}  // namespace mocap::test

[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (t_counting) g_counted.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
