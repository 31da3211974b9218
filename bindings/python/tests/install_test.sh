#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# pip-installs the Python package offline into a temporary venv (made from
# Debian's python3 with its system packages, for numpy and setuptools) and
# runs a short simulation with it from outside the source tree.
# Usage: install_test.sh SOURCE_DIR LIBRARY_DIR
set -euo pipefail
src=$1 libdir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$tmp/venv"
# From a copy: setuptools writes build/ and *.egg-info next to the sources.
mkdir "$tmp/src"
cp -r "$src/bindings/python/pyproject.toml" "$src/bindings/python/granulargas" "$tmp/src/"
"$tmp/venv/bin/pip" install --quiet --no-index --no-build-isolation --disable-pip-version-check "$tmp/src"
cd "$tmp"
GRANULARGAS_LIB_DIR=$libdir "$tmp/venv/bin/python" - <<'PY'
import granulargas as gg
assert "/venv/" in gg.__file__, gg.__file__
with gg.Sim(n_particles=64, seed=1) as sim:
    n = []
    sim.observe_collisions(lambda ev: n.append(len(ev)))
    sim.advance_time(0.5)
    assert sum(n) == sim.stats().collisions > 0
print("installed", gg.__version__, "from", gg.__file__, "with", gg.library_path)
PY
