#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Check the Julia binding against the C headers without Julia.

The headers are read by clang (-Xclang -ast-dump=json), so what is checked
is what a C compiler sees. The Julia source is read for its ccall, struct,
const and @cfunction forms (the binding writes them in one regular style).
Checked:
  - every public C function is ccalled, through fn(:name), with the C return
    type and, argument by argument, a Julia type that passes the C type (and
    as many arguments as the C function takes); no ccall names a function the
    headers lack;
  - every public C struct has a Julia struct with the same fields in the same
    order and matching types; records delivered as arrays (and structs
    nested in others) are immutable (isbits), the rest mutable;
  - every enum constant is a Julia const of the same value;
  - every callback typedef has an @cfunction trampoline with its signature.
Usage: check_binding.py CLANG INCLUDE_DIR BUILD_INCLUDE_DIR JULIA_SOURCE"""
import json
import re
import subprocess
import sys
import tempfile

STRUCTS = {"gg_config": "Config", "gg_stats": "Stats", "gg_collision_model": "CollisionModel",
           "gg_collision_event": "CollisionEvent", "gg_kick_event": "KickEvent",
           "gg_sample_event": "SampleEvent", "gg_collision_detail": "CollisionDetail",
           "gg_observer_def": "ObserverDef", "gg_measure_def": "MeasureDef", "gg_fit": "Fit",
           "gg_mixture": "Mixture", "gg_species_info": "SpeciesInfo", "gg_impact": "Impact",
           "gg_collision_record": "CollisionRecord"}
IMMUTABLE = {"CollisionEvent", "KickEvent", "SampleEvent", "CollisionDetail", "Impact", "CollisionRecord"}
OPAQUE = {"gg_sim", "gg_measure"}
SCALARS = {"int32_t": {"Int32", "Cint"}, "gg_status": {"Int32", "Cint"}, "uint32_t": {"UInt32"},
           "int64_t": {"Int64"}, "gg_observer_id": {"Int64"}, "uint64_t": {"UInt64"},
           "double": {"Float64", "Cdouble"}, "void": {"Cvoid"}}
CALLBACKS = {"gg_collision_callback", "gg_kick_callback", "gg_sample_callback",
             "gg_collision_detail_callback", "gg_collision_record_callback", "gg_restitution_callback"}


def c_ast(clang, include, build_include):
    with tempfile.NamedTemporaryFile("w", suffix=".c") as tu:
        tu.write('#include "granulargas/granulargas.h"\n#include "granulargas/measure.h"\n')
        tu.flush()
        out = subprocess.run([clang, "-fsyntax-only", "-Xclang", "-ast-dump=json", "-I", include,
                              "-I", build_include, tu.name], check=True, capture_output=True).stdout
    return json.loads(out)["inner"]


def norm(t):
    t = re.sub(r"\bconst\b", "", t)
    t = re.sub(r"\s+", "", t)
    return t.replace("struct", "")


def julia_types(ctype, where):
    """The Julia spellings that pass C type `ctype` (normalised)."""
    t = norm(ctype)
    if where == "field" and re.fullmatch(r"(\w+)\[(\d+)\]", t):
        base, n = re.fullmatch(r"(\w+)\[(\d+)\]", t).groups()
        return {f"NTuple{{{n},{j}}}" for j in julia_types(base, "field")}
    if t in SCALARS:
        return SCALARS[t]
    if t in STRUCTS:
        return {STRUCTS[t]}
    if t in CALLBACKS:
        return {"Ptr{Cvoid}"}
    if t == "char*":
        return {"Cstring", "Ptr{UInt8}", "Ptr{Cchar}"}
    if t == "char**":
        return {"Ref{Ptr{UInt8}}", "Ref{Cstring}", "Ptr{Ptr{UInt8}}"}
    if t == "void*":
        return {"Ptr{Cvoid}"}
    m = re.fullmatch(r"(\w+)\*", t)
    if m and m.group(1) in OPAQUE:
        return {"Ptr{Cvoid}"}
    m = re.fullmatch(r"(\w+)\*\*", t)
    if m and m.group(1) in OPAQUE:
        return {"Ref{Ptr{Cvoid}}", "Ptr{Ptr{Cvoid}}"}
    if m is None:
        m = re.fullmatch(r"(\w+)\*", t)
        if m:
            inner = julia_types(m.group(1), "pointee")
            if where == "field":
                return {f"Ptr{{{j}}}" for j in inner}
            return {f"{w}{{{j}}}" for j in inner for w in ("Ptr", "Ref")}
    raise SystemExit(f"check_binding.py does not know the C type {ctype!r}")


def split_top(s):
    """Split at commas not inside brackets or parentheses."""
    parts, depth, cur = [], 0, ""
    for ch in s:
        if ch in "({[":
            depth += 1
        elif ch in ")}]":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        parts.append(cur.strip())
    return parts


def calls(src, word):
    """The argument lists of every `word(...)` in src."""
    for m in re.finditer(re.escape(word) + r"\(", src):
        depth, k = 1, m.end()
        while depth:
            depth += {"(": 1, ")": -1}.get(src[k], 0)
            k += 1
        yield split_top(src[m.end():k - 1])


def tuple_items(s):
    s = s.strip()
    if not (s.startswith("(") and s.endswith(")")):
        return None
    return [x.replace(" ", "") for x in split_top(s[1:-1])]


def main():
    clang, include, build_include, source = sys.argv[1:5]
    ast = c_ast(clang, include, build_include)
    src = open(source).read()
    src_nocomment = re.sub(r"#.*", "", src)
    errors = []
    functions, records, enums, typedefs = {}, {}, {}, {}
    for d in ast:
        name = d.get("name", "")
        if not name.startswith("gg_"):
            continue
        if d["kind"] == "FunctionDecl":
            ret = d["type"]["qualType"].split("(")[0].strip()
            params = [p["type"]["qualType"] for p in d.get("inner", []) if p["kind"] == "ParmVarDecl"]
            functions[name] = (ret, params)
        elif d["kind"] == "RecordDecl" and d.get("completeDefinition"):
            records[name] = [(f["name"], f["type"]["qualType"]) for f in d.get("inner", [])
                             if f["kind"] == "FieldDecl"]
        elif d["kind"] == "EnumDecl":
            for e in d.get("inner", []):
                if e["kind"] == "EnumConstantDecl":
                    values = [x.get("value") for x in e.get("inner", []) if "value" in x]
                    enums[e["name"]] = int(values[0]) if values else None
        elif d["kind"] == "TypedefDecl" and name in CALLBACKS:
            typedefs[name] = d["type"]["qualType"]

    # ---- functions
    seen = {}
    for args in calls(src_nocomment, "ccall"):
        m = re.fullmatch(r"fn\(:(\w+)\)", args[0].replace(" ", ""))
        if not m:
            errors.append(f"ccall not through fn(:name): {args[0]}")
            continue
        name = m.group(1)
        if name not in functions:
            errors.append(f"ccall of {name}, which the headers do not declare")
            continue
        seen[name] = seen.get(name, 0) + 1
        ret, params = functions[name]
        if args[1].replace(" ", "") not in julia_types(ret, "return"):
            errors.append(f"{name}: returns {ret}, ccall says {args[1]}")
        types = tuple_items(args[2])
        if types is None:
            errors.append(f"{name}: argument types are not a literal tuple: {args[2]}")
            continue
        if len(types) != len(params) or len(args) - 3 != len(params):
            errors.append(f"{name}: C takes {len(params)} arguments, ccall declares {len(types)} "
                          f"and passes {len(args) - 3}")
            continue
        for k, (jt, ct) in enumerate(zip(types, params)):
            if jt not in julia_types(ct, "argument"):
                errors.append(f"{name}: argument {k + 1} is {ct} in C, {jt} in Julia "
                              f"(expected one of {sorted(julia_types(ct, 'argument'))})")
    for name in sorted(set(functions) - set(seen)):
        errors.append(f"{name} is not bound")

    # ---- structs
    for cname, fields in records.items():
        jname = STRUCTS.get(cname)
        if jname is None:
            errors.append(f"struct {cname} has no Julia counterpart in the checker's table")
            continue
        m = re.search(r"^(mutable\s+)?struct\s+" + jname + r"\b\s*\n(.*?)^end", src_nocomment, re.M | re.S)
        if not m:
            errors.append(f"struct {cname}: no Julia struct {jname}")
            continue
        mutable = bool(m.group(1))
        if jname in IMMUTABLE and mutable:
            errors.append(f"{jname} must be immutable (records arrive as arrays, or nest in structs)")
        if jname not in IMMUTABLE and not mutable:
            errors.append(f"{jname} should be mutable (the library fills it through a pointer)")
        jfields = [tuple(x.strip() for x in line.split("::", 1))
                   for line in m.group(2).splitlines() if "::" in line]
        if [f for f, _ in jfields] != [f for f, _ in fields]:
            errors.append(f"{jname}: fields {[f for f, _ in jfields]} differ from C's {[f for f, _ in fields]}")
            continue
        for (fname, jt), (_, ct) in zip(jfields, fields):
            if jt.replace(" ", "") not in julia_types(ct, "field"):
                errors.append(f"{jname}.{fname}: C {ct}, Julia {jt}")

    # ---- enum constants
    for name, value in enums.items():
        m = re.search(r"^const\s+" + name + r"\s*=\s*Int32\((-?\d+)\)", src_nocomment, re.M)
        if not m:
            errors.append(f"enum constant {name} is not defined as const {name} = Int32(...)")
        elif value is not None and int(m.group(1)) != value:
            errors.append(f"{name} = {m.group(1)} in Julia, {value} in C")

    # ---- callback trampolines
    cfuncs = [tuple(x.replace(" ", "") for x in [a[1]] + (tuple_items(a[2]) or []))
              for a in calls(src_nocomment, "@cfunction")]
    for name, qual in typedefs.items():
        m = re.fullmatch(r"(.*?)\(\*\)\((.*)\)", qual.strip())
        ret, params = m.group(1), [p.strip() for p in m.group(2).split(",")]
        ok = any(len(cf) == len(params) + 1 and cf[0] in julia_types(ret, "return")
                 and all(j in julia_types(c, "argument") and not j.startswith("Ref")
                         for j, c in zip(cf[1:], params)) for cf in cfuncs)
        if not ok:
            errors.append(f"no @cfunction matches {name}: {qual}")

    for e in errors:
        print("ERROR:", e)
    print(f"{len(functions)} functions ({sum(seen.values())} ccalls), {len(records)} structs, "
          f"{len(enums)} enum constants, {len(typedefs)} callback types checked: {len(errors)} errors")
    return 1 if errors or len(functions) < 50 else 0


if __name__ == "__main__":
    sys.exit(main())
