/* SPDX-License-Identifier: GPL-3.0-or-later */
/**
 * @file export.h
 * @brief Symbol visibility macro for the granulargas C interface.
 *
 * Every public function is declared with GG_API. Building the library
 * defines `GG_BUILDING_LIBRARY` so that the symbols are exported from a
 * library compiled with `-fvisibility=hidden`; a static build of a consumer
 * may define `GG_STATIC` to drop the attribute. Nothing else is exported.
 */
#ifndef GRANULARGAS_EXPORT_H
#define GRANULARGAS_EXPORT_H

#if defined(GG_STATIC)
/** Marks a public symbol (empty for static consumers). */
#define GG_API
#elif defined(_WIN32)
#if defined(GG_BUILDING_LIBRARY)
#define GG_API __declspec(dllexport)
#else
#define GG_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define GG_API __attribute__((visibility("default")))
#else
#define GG_API
#endif

#endif /* GRANULARGAS_EXPORT_H */
