# SPDX-License-Identifier: GPL-3.0-or-later
# Errors: GranularGasError, CallbackError, and checking statuses. Included by GranularGas.jl, in module GranularGas.

# ---- errors ---------------------------------------------------------------------------

"A failing call: the status, its description and the library's message."
struct GranularGasError <: Exception
    status::Int32
    description::String
    message::String
end
Base.showerror(io::IO, e::GranularGasError) =
    print(io, "granulargas: ", e.description, " (status ", e.status, "): ", e.message)

"An exception thrown by an observer: the run was stopped and the advance call rethrows it."
struct CallbackError <: Exception
    exception::Any
    backtrace::Vector{Any}
end
function Base.showerror(io::IO, e::CallbackError)
    print(io, "granulargas: an observer threw, the run was stopped: ")
    showerror(io, e.exception)
end

status_text(status) = unsafe_string(gg_status_string(status))
last_error() = unsafe_string(gg_last_error())

# Throw on failure; GG_OK and GG_STOPPED pass (returned).
function check(status::Int32, message::Function = last_error)
    (status == GG_OK || status == GG_STOPPED) && return status
    throw(GranularGasError(status, status_text(status), message()))
end

"Version of the loaded library as a VersionNumber."
version() = VersionNumber(unsafe_string(gg_version_string()))
