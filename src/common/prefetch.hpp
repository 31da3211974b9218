// SPDX-License-Identifier: GPL-3.0-or-later
// A hint to start loading the cache line holding *p, for every compiler: the
// event loop names the data of the next event ahead of time, because at large
// N each event otherwise begins with cache misses in a row. A no-op where the
// compiler offers no prefetch; results never depend on it. Always inlined:
// left out of line, it is a call to a function without side effects, which
// GCC deletes.
#pragma once

#include "common/inline.hpp"

#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h>
#endif

namespace gg {

GG_ALWAYS_INLINE void prefetch(const void* p) {
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(p);
#elif defined(_MSC_VER) && (defined(_M_X64) || defined(_M_IX86))
    _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0);
#elif defined(_MSC_VER) && defined(_M_ARM64)
    __prefetch(p);
#else
    (void)p;
#endif
}

}  // namespace gg
