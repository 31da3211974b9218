// SPDX-License-Identifier: GPL-3.0-or-later
// gg_status_string, gg_last_error, gg_last_error_field, gg_version.
#include "capi/error_state.hpp"

namespace {
thread_local std::string t_last_error;
thread_local const char* t_last_field = "";
}  // namespace

namespace gg {
gg_status set_thread_error(gg_status status, std::string msg, const char* field) {
    t_last_field = field ? field : "";
    try {
        t_last_error = std::move(msg);
    } catch (...) {
    }
    return status;
}
}  // namespace gg

extern "C" {

GG_API const char* gg_status_string(gg_status status) {
    switch (status) {
        case GG_OK: return "success";
        case GG_STOPPED: return "stopped by an observer";
        case GG_ERR_NULL_POINTER: return "null pointer argument";
        case GG_ERR_STRUCT_SIZE: return "unknown struct_size";
        case GG_ERR_NOT_FINITE: return "value is NaN or infinite";
        case GG_ERR_OUT_OF_RANGE: return "value out of range";
        case GG_ERR_INVALID_ARGUMENT: return "inconsistent arguments";
        case GG_ERR_ARRAY_LENGTH: return "wrong array length";
        case GG_ERR_OVERLAP: return "disks overlap";
        case GG_ERR_OUTSIDE_BOX: return "position outside the box";
        case GG_ERR_PLACEMENT_FAILED: return "initial placement failed";
        case GG_ERR_OUT_OF_MEMORY: return "out of memory";
        case GG_ERR_IN_CALLBACK: return "not allowed inside an observer callback";
        case GG_ERR_NOT_FOUND: return "no such observer or result";
        case GG_ERR_CALLBACK_FAILED: return "an observer callback failed";
        case GG_ERR_INTERNAL: return "internal error";
        case GG_ERR_NO_EVENTS: return "no further event can happen";
        case GG_ERR_COLLAPSE: return "inelastic collapse";
        case GG_ERR_CHECKPOINT: return "invalid checkpoint";
        case GG_ERR_IO: return "input/output error";
        case GG_ERR_NOT_ENOUGH_DATA: return "not enough data for this result";
        case GG_ERR_FIT_FAILED: return "fit failed";
        case GG_ERR_BUSY: return "handle in use by another thread";
        default: return "unknown status";
    }
}

GG_API const char* gg_last_error(void) { return t_last_error.c_str(); }

GG_API const char* gg_last_error_field(void) { return t_last_field; }

GG_API uint32_t gg_version(void) { return GG_VERSION_NUMBER; }

GG_API const char* gg_version_string(void) { return GG_VERSION_STRING; }

}  // extern "C"
