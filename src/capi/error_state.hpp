// SPDX-License-Identifier: GPL-3.0-or-later
// Failure reporting across the C boundary: a Failure (common/failure.hpp)
// becomes a status returned to the caller and a message kept per handle and
// per thread. Every C entry point runs its body through guard(), which also
// turns any escaping C++ exception into a status.
#pragma once

#include <new>
#include <string>
#include <utility>

#include "common/failure.hpp"
#include "granulargas/granulargas.h"

namespace gg {

// Records msg, and the field it is about (a static string, or ""), as this
// thread's last error and returns status.
gg_status set_thread_error(gg_status status, std::string msg, const char* field = "");

// The failure of any call given a NULL handle (no handle to hold the message).
inline gg_status null_handle(const char* fn) {
    return set_thread_error(GG_ERR_NULL_POINTER, std::string(fn) + ": sim is NULL");
}

// Runs body() and converts exceptions; `sink` (may be null) also receives
// the message of any failure.
template <class Body>
gg_status guard(std::string* sink, Body&& body) {
    gg_status st;
    std::string msg;
    const char* field = "";
    try {
        Failure f = body();
        st = f.status;
        msg = std::move(f.message);
        field = f.field;
    } catch (const std::bad_alloc&) {
        st = GG_ERR_OUT_OF_MEMORY;
        msg = "out of memory";
    } catch (const std::exception& e) {
        st = GG_ERR_INTERNAL;
        msg = std::string("internal error: ") + e.what();
    } catch (...) {
        st = GG_ERR_INTERNAL;
        msg = "internal error: unknown exception";
    }
    if (st != GG_OK && st != GG_STOPPED) {
        if (sink) {
            try {
                *sink = msg;
            } catch (...) {
            }
        }
        return set_thread_error(st, std::move(msg), field);
    }
    return st;
}

}  // namespace gg
