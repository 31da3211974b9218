// SPDX-License-Identifier: GPL-3.0-or-later
// GG_ALWAYS_INLINE: for a function the event loop calls once per event that
// the compiler would otherwise keep out of line (too large for its
// heuristics), at the price of a call per event. Results never depend on it.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define GG_ALWAYS_INLINE inline __attribute__((always_inline))
#define GG_ALWAYS_INLINE_LAMBDA __attribute__((always_inline))
#elif defined(_MSC_VER)
#define GG_ALWAYS_INLINE __forceinline
#define GG_ALWAYS_INLINE_LAMBDA
#else
#define GG_ALWAYS_INLINE inline
#define GG_ALWAYS_INLINE_LAMBDA
#endif
