#pragma once
/// @file allocation_counter.hpp
/// Replaces the global operator new/new[] (and their deletes) with ones that count calls, for
/// the no-allocation tests (docs/architecture.md: no allocation inside a control step).
/// Include it in exactly ONE source file of a test executable: it defines the replacements.
#include <atomic>
#include <cstdlib>
#include <new>

namespace neurohex::test {

inline std::atomic<long long> g_allocations{0};

/// How many times `call()` called operator new or new[].
template <class Call>
long long allocations_during(Call&& call) {
  const long long before = g_allocations.load();
  call();
  return g_allocations.load() - before;
}

}  // namespace neurohex::test

namespace neurohex::test::detail {
inline void* counted_malloc(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace neurohex::test::detail

void* operator new(std::size_t size) {
  return neurohex::test::detail::counted_malloc(size);
}
void* operator new[](std::size_t size) {
  return neurohex::test::detail::counted_malloc(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
