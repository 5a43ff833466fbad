// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Routes the runtime's containers through the game's allocator hooks, so that a game that
// counts or pools its memory sees all of Enliven's. The hooks have enl_allocator's shape
// (the C API passes its own through), but the runtime does not include the C header.

#include <cstddef>
#include <cstdlib>
#include <new>

namespace enliven::runtime {

/// The game's allocator: both functions null means malloc/free.
struct Allocator {
  void* (*alloc)(size_t size, void* user_data) = nullptr;
  void (*free)(void* ptr, void* user_data) = nullptr;
  void* user_data = nullptr;
};

struct Hooks {
  Allocator allocator{};

  void* Alloc(size_t size) const {
    return allocator.alloc ? allocator.alloc(size, allocator.user_data) : std::malloc(size);
  }
  void Free(void* p) const {
    if (!p) return;
    if (allocator.free)
      allocator.free(p, allocator.user_data);
    else
      std::free(p);
  }
};

template <typename T>
struct HookAllocator {
  using value_type = T;
  const Hooks* hooks = nullptr;

  explicit HookAllocator(const Hooks* h) : hooks(h) {}
  template <typename U>
  HookAllocator(const HookAllocator<U>& other) : hooks(other.hooks) {}  // NOLINT

  T* allocate(size_t n) {
    void* p = hooks->Alloc(n * sizeof(T));
    if (!p) throw std::bad_alloc();  // the C API turns it into ENL_ERROR_OUT_OF_MEMORY
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t) { hooks->Free(p); }
  template <typename U>
  bool operator==(const HookAllocator<U>& o) const { return hooks == o.hooks; }
};

}  // namespace enliven::runtime
