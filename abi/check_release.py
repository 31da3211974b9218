#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Check that a release's numbers agree with each other.

  check_release.py SOURCE_DIR BUILD_DIR

CHANGELOG.md's top versioned entry and the four bindings' package versions
must name the version in CMakeLists.txt; the
functions its entries list as added since 0.1.0 must be exactly the
functions the built library exports beyond the 0.1.0 baseline
(abi/granulargas.abi), each added once; the top entry's struct sizes must be
those src/capi/struct_sizes.hpp accepts; its checkpoint formats those
src/checkpoint/checkpoint_format.hpp writes and reads. An '## Unreleased'
entry above the versioned ones, when there is one, is the top entry: what
main adds after the last release. Exit status 1 with
every disagreement listed, 0 when all agree.
"""
import re
import subprocess
import sys


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def entries(changelog):
    """[(version, text)] in file order, from '## X.Y.Z' headings (and '## Unreleased')."""
    parts = re.split(r"^## (\d+\.\d+\.\d+|Unreleased)\b.*$", changelog, flags=re.M)
    return [(parts[k], parts[k + 1]) for k in range(1, len(parts), 2)]


def field(text, label):
    """The text after '**label:**' up to the next blank line, or None."""
    m = re.search(r"^\*\*" + re.escape(label) + r":\*\*(.*?)(?:\n\s*\n|\Z)", text, re.M | re.S)
    return " ".join(m.group(1).split()) if m else None


def main(src, build):
    problems = []
    version = re.search(r"^project\(granulargas VERSION (\d+\.\d+\.\d+)", read(f"{src}/CMakeLists.txt"), re.M).group(1)
    releases = entries(read(f"{src}/CHANGELOG.md"))
    if not releases:
        return ["CHANGELOG.md has no '## X.Y.Z' entry"]
    top_version, top = releases[0]
    versioned = [v for v, _ in releases if v != "Unreleased"]
    if not versioned or versioned[0] != version:
        problems.append(f"CHANGELOG.md's top versioned entry is {versioned[0] if versioned else '(none)'}, "
                        f"CMakeLists.txt says {version}")
    for path, pattern in (("bindings/python/pyproject.toml", r'^version = "([^"]+)"'),
                          ("bindings/python/granulargas/__init__.py", r'^__version__ = "([^"]+)"'),
                          ("bindings/rust/Cargo.toml", r'^version = "([^"]+)"'),
                          ("bindings/julia/Project.toml", r'^version = "([^"]+)"')):
        m = re.search(pattern, read(f"{src}/{path}"), re.M)
        if not m or m.group(1) != version:
            problems.append(f"{path} gives version {m.group(1) if m else '(none)'}, CMakeLists.txt {version}")
    if releases[-1][0] != "0.1.0":
        problems.append("CHANGELOG.md's last entry must be 0.1.0, the ABI baseline")

    # Functions: the baseline's, the library's, and what the entries say was added.
    baseline = set(re.findall(r"<elf-symbol name='(gg_\w+)'", read(f"{src}/abi/granulargas.abi")))
    nm = subprocess.run(["nm", "-D", "--defined-only", f"{build}/libgranulargas.so"],
                        capture_output=True, text=True, check=True).stdout
    exported = {line.split()[-1].split("@")[0] for line in nm.splitlines()
                if line.split() and line.split()[-1].startswith("gg_")}
    missing = baseline - exported
    if missing:
        problems.append("functions of the 0.1.0 baseline the library no longer exports: " + ", ".join(sorted(missing)))
    listed = {}
    for v, text in releases[:-1]:
        added = field(text, "Functions added")
        if added is None:
            problems.append(f"entry {v} has no '**Functions added:**' line (write 'none')")
            continue
        for name in re.findall(r"`(gg_\w+)`", added):
            if name in listed:
                problems.append(f"{name} is listed as added in {listed[name]} and again in {v}")
            listed.setdefault(name, v)
    new = exported - baseline
    for name in sorted(new - set(listed)):
        problems.append(f"{name} is exported beyond 0.1.0 but no CHANGELOG entry lists it as added")
    for name in sorted(set(listed) - new):
        problems.append(f"{name} is listed as added in {listed[name]} but the library does not export it"
                        + (" (it is in the 0.1.0 baseline)" if name in baseline else ""))

    # Struct sizes accepted.
    sizes_src = read(f"{src}/src/capi/struct_sizes.hpp")
    accepted = {name: sorted(int(x) for x in sizes.split(","))
                for name, sizes in re.findall(
                    r"struct Released<(gg_\w+)> \{\s*static constexpr uint32_t sizes\[\] = \{([\d, ]+)\}", sizes_src)}
    told = field(top, "Struct sizes accepted")
    if told is None:
        problems.append(f"entry {top_version} has no '**Struct sizes accepted:**' line")
    else:
        said = {name: sorted(int(x) for x in re.findall(r"\d+", sizes))
                for name, sizes in re.findall(r"`(gg_\w+)`\s*([\d, ]+)", told)}
        if said != accepted:
            problems.append(f"struct sizes: CHANGELOG says {said}, src/capi/struct_sizes.hpp accepts {accepted}")

    # Checkpoint formats.
    fmt = read(f"{src}/src/checkpoint/checkpoint_format.hpp")
    written = int(re.search(r"kCheckpointVersion = (\d+)", fmt).group(1))
    oldest = int(re.search(r"kOldestCheckpointVersion = (\d+)", fmt).group(1))
    told = field(top, "Checkpoints")
    m = told and re.search(r"writes format (\d+); reads formats (\d+) to (\d+)", told)
    if not m:
        problems.append(f"entry {top_version} needs '**Checkpoints:** writes format N; reads formats A to B'")
    elif (int(m.group(1)), int(m.group(2)), int(m.group(3))) != (written, oldest, written):
        problems.append(f"checkpoints: CHANGELOG says writes {m.group(1)}, reads {m.group(2)} to {m.group(3)}; "
                        f"the library writes {written} and reads {oldest} to {written}")
    return problems


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    found = main(sys.argv[1], sys.argv[2])
    for p in found:
        print("release check:", p)
    if not found:
        print("release check: CHANGELOG.md, the version, the exported functions, struct sizes and "
              "checkpoint formats agree")
    sys.exit(1 if found else 0)
