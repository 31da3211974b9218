#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Builds the Rust example of docs/bindings_rust.md as a new user would: a crate
whose Cargo.toml has the docs' [dependencies] line, next to a link named
`granulargas` to the source tree (so that the docs' relative path is used
as written), the docs' program as its main.rs, `cargo build --offline` with
warnings as errors; then runs it.
Usage: docs_example.py SOURCE_DIR LIBRARY_DIR TARGET_DIR CARGO"""
import os
import re
import subprocess
import sys
import tempfile

src, libdir, target, cargo = sys.argv[1:5]
with open(os.path.join(src, "docs", "bindings_rust.md")) as f:
    rust = f.read()
toml = re.search(r"```toml\n(.*?)```", rust, re.S).group(1)
program = re.search(r"```rust\n(.*?)```", rust, re.S).group(1)
build = re.search(r"^    (.*cargo build --offline)$", rust, re.M).group(1)
dependency = re.search(r"^granulargas = .*$", toml, re.M).group(0)
if "path = \"../granulargas/bindings/rust\"" not in dependency:
    sys.exit(f"unexpected dependency line: {dependency}")

with tempfile.TemporaryDirectory() as tmp:
    os.symlink(os.path.abspath(src), os.path.join(tmp, "granulargas"))
    app = os.path.join(tmp, "app")
    os.makedirs(os.path.join(app, "src"))
    with open(os.path.join(app, "Cargo.toml"), "w") as f:
        f.write('[package]\nname = "app"\nversion = "0.1.0"\nedition = "2021"\n\n' + toml)
    with open(os.path.join(app, "src", "main.rs"), "w") as f:
        f.write(program)
    env = dict(os.environ, CARGO_TARGET_DIR=target, RUSTFLAGS="-Dwarnings", LD_LIBRARY_PATH=libdir,
               PATH=os.path.dirname(cargo) + os.pathsep + os.environ.get("PATH", ""))
    # The docs' command names ../granulargas/build; here the build tree is LIBRARY_DIR.
    command = build.replace("../granulargas/build", libdir)
    print("+", command, flush=True)
    subprocess.run(command, shell=True, cwd=app, env=env, check=True)
    out = subprocess.run([os.path.join(target, "debug", "app")], env=env, check=True, capture_output=True,
                         text=True).stdout
    print(out, end="")
    if "collisions dissipated" not in out or "T_g = " not in out:
        sys.exit("the example printed something else")
