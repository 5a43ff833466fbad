// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Argument checks shared by the C API files. Each returns ENL_OK or the failing result
// with the last-error message already set, naming the function.

#include <cmath>
#include <exception>
#include <new>

#include "context.h"
#include "last_error.h"

namespace enliven::bridge {

inline enl_result CheckContext(const enl_context* context, const char* fn) {
  return context ? ENL_OK : Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: context is NULL", fn);
}

inline enl_result CheckPointer(const void* p, const char* what, const char* fn) {
  return p ? ENL_OK : Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: %s is NULL", fn, what);
}

/// Finite and in [lo, hi] (NaN and infinities are out).
inline bool InRange(float v, float lo, float hi) { return std::isfinite(v) && v >= lo && v <= hi; }

/// `v` must be finite and in [lo, hi]; the message names `what`.
inline enl_result CheckRange(float v, float lo, float hi, const char* what, const char* fn) {
  if (!InRange(v, lo, hi))
    return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: %s %g is not in [%g, %g]", fn, what,
                static_cast<double>(v), static_cast<double>(lo), static_cast<double>(hi));
  return ENL_OK;
}

inline bool Finite(const float* v, int n) {
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(v[k])) return false;
  return true;
}

inline enl_result CheckDt(float dt, const char* fn) {
  if (!std::isfinite(dt) || dt < 0.0f || dt > ENL_MAX_DT)
    return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: dt %g is not in [0, %g] seconds", fn,
                static_cast<double>(dt), static_cast<double>(ENL_MAX_DT));
  return ENL_OK;
}

/// Resolves a character handle to its dense index.
inline enl_result ResolveCharacter(const enl_context* context, enl_character c, const char* fn,
                                   uint32_t* dense) {
  if (enl_result r = CheckContext(context, fn); r != ENL_OK) return r;
  *dense = context->characters.Resolve(c.id);
  if (*dense == CharacterPool::kInvalid)
    return Fail(ENL_ERROR_INVALID_HANDLE, "%s: character handle 0x%08x is not alive", fn, c.id);
  return ENL_OK;
}

}  // namespace enliven::bridge

#define ENL_TRY(expr)                             \
  do {                                            \
    if (const enl_result r_ = (expr); r_ != ENL_OK) \
      return r_;                                  \
  } while (0)

namespace enliven::bridge {

/// Runs the body of a C API call so that no exception ever reaches the caller (a C or
/// Python host would abort): allocation failure becomes ENL_ERROR_OUT_OF_MEMORY, anything
/// else ENL_ERROR_INVALID_DATA with what it said. Every entry point that returns enl_result
/// goes through here.
template <typename Body>
enl_result Guarded(const char* fn, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
  } catch (const std::exception& e) {
    return Fail(ENL_ERROR_INVALID_DATA, "%s: failed: %s", fn, e.what());
  } catch (...) {
    return Fail(ENL_ERROR_INVALID_DATA, "%s: failed with an unknown exception", fn);
  }
}

/// Guarded() for a call on a context: a failure also goes to the context's logger, as
/// ENL_LOG_ERROR with enl_last_error()'s message, from the calling thread. The updates
/// use the plain Guarded(): the header promises the logger is never called from them.
template <typename Body>
enl_result Guarded(const enl_context* context, const char* fn, Body&& body) noexcept {
  const enl_result r = Guarded(fn, static_cast<Body&&>(body));
  if (r != ENL_OK && context) context->Log(ENL_LOG_ERROR, enl_last_error());
  return r;
}

}  // namespace enliven::bridge
