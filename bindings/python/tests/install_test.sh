#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the pip install commands exactly as README.md and docs/bindings_python.md
# write them (read from those files), offline, in a copy of the source
# layout, then a short simulation with the installed package from outside
# the source tree; fails if pip wrote anything into bindings/python.
# Usage: install_test.sh SOURCE_DIR LIBRARY_DIR
set -euo pipefail
src=$1 libdir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

readme=$(grep -o '`/usr/bin/python3 -m venv[^`]*`' "$src/README.md" | tr -d '`')
docs=$(grep -E '^    (/usr/bin/python3 -m venv|venv/bin/pip install)' "$src/docs/bindings_python.md" | sed 's/^    //')
[ -n "$readme" ] || { echo "README.md shows no '/usr/bin/python3 -m venv ...' install command"; exit 1; }
[ "$(printf '%s\n' "$docs" | wc -l)" -eq 2 ] || { echo "docs/bindings_python.md: expected 2 install lines: $docs"; exit 1; }

try() {  # what, commands
  local root=$tmp/$1
  mkdir -p "$root/bindings"
  cp -r "$src/bindings/python" "$root/bindings/python"
  find "$root/bindings/python" -name __pycache__ -prune -exec rm -rf {} +
  (cd "$root" && find bindings/python | sort) > "$tmp/$1.before"
  echo "== $1: $2"
  # No index, and no proxy to reach one through: what works here works offline.
  (cd "$root" && env -u PIP_INDEX_URL PIP_NO_INDEX=1 http_proxy=http://0.0.0.0:9 https_proxy=http://0.0.0.0:9 \
       PIP_DISABLE_PIP_VERSION_CHECK=1 bash -euo pipefail -c "$2")
  (cd "$root" && find bindings/python | sort) > "$tmp/$1.after"
  if ! diff "$tmp/$1.before" "$tmp/$1.after"; then
    echo "$1: pip wrote into the source tree (lines marked >)"; exit 1
  fi
  cd "$tmp"
  GRANULARGAS_LIB_DIR=$libdir "$root/venv/bin/python" - <<'PY'
import granulargas as gg
assert "/venv/" in gg.__file__, gg.__file__
with gg.Sim(n_particles=64, seed=1) as sim:
    with sim.record(collisions=True) as rec:
        sim.advance_time(0.5)
    assert len(rec.collisions) == sim.stats().collisions > 0
import os
assert os.path.exists(os.path.join(os.path.dirname(gg.__file__), "py.typed"))
print("installed", gg.__version__, "from", gg.__file__, "with", gg.library_path)
PY
}

try readme "$readme"
try docs "$(printf '%s\n' "$docs" | paste -sd'&' | sed 's/&/ \&\& /g')"
