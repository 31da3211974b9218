// SPDX-License-Identifier: GPL-3.0-or-later
// How the library's inside reports a failure it can name: a status of the C
// interface plus a readable message, returned, never thrown. Configuration,
// checkpoint and measurement code return one; the C shims (capi/) hand it to
// the caller. Only memory exhaustion travels as an exception (std::bad_alloc),
// which capi/error_state.hpp turns into GG_ERR_OUT_OF_MEMORY at the boundary.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>

#include "granulargas/granulargas.h"

namespace gg {

struct Failure {
    gg_status status;
    std::string message;
    // The member of the caller's struct the failure is about (a static
    // string, gg_last_error_field()), or "".
    const char* field = "";
    bool failed() const { return status != GG_OK; }
};

inline Failure ok() { return Failure{GG_OK, {}}; }
inline Failure fail(gg_status s, std::string m) { return Failure{s, std::move(m)}; }
// A failure about the field `field` of the caller's struct.
inline Failure fail(gg_status s, std::string m, const char* field) { return Failure{s, std::move(m), field}; }
// f with `prefix` before its message, naming the same field.
inline Failure prefixed(Failure f, const std::string& prefix) {
    f.message = prefix + f.message;
    return f;
}

// The first failed one of independent checks (all are evaluated), or ok().
inline Failure first_failure(std::initializer_list<Failure> checks) {
    for (const Failure& f : checks)
        if (f.failed()) return f;
    return ok();
}

}  // namespace gg
