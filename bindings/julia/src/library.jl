# SPDX-License-Identifier: GPL-3.0-or-later
# Finding the C library at run time and its symbols. Included by GranularGas.jl, in module GranularGas.

# ---- locating the library ---------------------------------------------------------

const LIBRARY = Ref{Ptr{Cvoid}}(C_NULL)
const LIBRARY_PATH = Ref{String}("")
const SYMBOLS = Dict{Symbol,Ptr{Cvoid}}()

function find_library_path()
    env = get(ENV, "GRANULARGAS_LIB", "")
    isempty(env) || return env
    found = Libdl.find_library(["libgranulargas", "libgranulargas.so.0"])
    isempty(found) || return found
    libdir = try
        strip(read(`pkg-config --variable=libdir granulargas`, String))
    catch
        ""
    end
    if !isempty(libdir)
        for name in ("libgranulargas.so.0", "libgranulargas.so", "libgranulargas.dylib")
            path = joinpath(libdir, name)
            isfile(path) && return path
        end
    end
    error("granulargas: library not found; set GRANULARGAS_LIB to the path of libgranulargas.so, " *
          "or make it findable by the dynamic loader or pkg-config")
end

"The loaded library's handle (loaded on first use)."
function library()
    if LIBRARY[] == C_NULL
        LIBRARY_PATH[] = find_library_path()
        LIBRARY[] = Libdl.dlopen(LIBRARY_PATH[])
    end
    return LIBRARY[]
end

"Address of a C function of the library."
fn(name::Symbol) = get!(() -> Libdl.dlsym(library(), name), SYMBOLS, name)
