// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Counts heap allocations made on this thread while a CountAllocations is alive, so that a
// job's no-allocation promise is measured rather than assumed, and makes a chosen one fail
// (FailAllocation) so that tests can throw inside any call. It replaces the global
// operator new/delete, so include it from exactly one translation unit per test binary.
// Outside a counting window it is plain malloc/free, as the default operator new is.

#include <cstddef>
#include <cstdlib>
#include <new>

namespace enliven::test {
inline thread_local bool t_count_allocations = false;
inline thread_local size_t t_allocations = 0;
/// Fault injection: while non-zero, counts down on every allocation of this thread and
/// throws std::bad_alloc from the one that brings it to zero.
inline thread_local size_t t_fail_countdown = 0;
inline thread_local bool t_failed = false;

/// Makes the `n`th allocation from now on this thread throw std::bad_alloc (n >= 1), for
/// its lifetime. `failed()` says whether it did.
class FailAllocation {
 public:
  explicit FailAllocation(size_t n) {
    t_failed = false;
    t_fail_countdown = n;
  }
  ~FailAllocation() { t_fail_countdown = 0; }
  FailAllocation(const FailAllocation&) = delete;
  FailAllocation& operator=(const FailAllocation&) = delete;
  bool failed() const { return t_failed; }
};

/// Counts the allocations made during its lifetime: `count()`.
class CountAllocations {
 public:
  CountAllocations() : start_(t_allocations) { t_count_allocations = true; }
  ~CountAllocations() { t_count_allocations = false; }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  size_t count() const { return t_allocations - start_; }

 private:
  size_t start_;
};
}  // namespace enliven::test

// Out of line, so that GCC does not pair an inlined free() with operator new and warn.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (enliven::test::t_count_allocations) ++enliven::test::t_allocations;
  if (enliven::test::t_fail_countdown != 0 && --enliven::test::t_fail_countdown == 0) {
    enliven::test::t_failed = true;
    throw std::bad_alloc();
  }
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them). The standard's
// default would call the operator new above, but a sanitizer's runtime supplies its own,
// whose blocks the operator delete above would then free() (ASan: alloc-dealloc-mismatch).
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
