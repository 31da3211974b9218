#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# ABI gate: compares a freshly built libgranulargas.so (built with -g) with
# the committed baseline abi/granulargas.abi, the interface of 0.1.0, using
# abigail's abidiff. The baseline is never regenerated within major version
# 0: every 0.x library must keep 0.1.0's interface (docs/abi.md).
#   abidiff's exit status is a bit mask: 1 error, 2 usage error,
#   4 ABI change, 8 incompatible change. abidiff sets 8 only for removed
#   symbols; a changed struct layout behind an existing function is only 4.
#   So the gate also reads abidiff's summary: any removed or changed
#   function or variable fails, and only additions pass (reported).
#   abi/appendable.suppr lets the struct_size-versioned structs grow at
#   their end (the library accepts every released size); nothing else.
# Usage: abi/check_abi.sh BUILD_DIR        (a build with debug information)
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")
build=$1
lib=$build/libgranulargas.so
baseline=$here/granulargas.abi

report=$(abidiff --drop-private-types --exported-interfaces-only --suppressions "$here/appendable.suppr" \
                 --headers-dir2 "$src/include/granulargas" \
                 --headers-dir2 "$build/include/granulargas" "$baseline" "$lib")
rc=$?
echo "abidiff $baseline $lib -> exit $rc"
[ -n "$report" ] && echo "$report"
if (( rc & 3 )); then echo "ABI gate: abidiff failed to run"; exit 1; fi
if (( rc & 8 )); then echo "ABI gate: INCOMPATIBLE change against the baseline"; exit 1; fi
if (( rc & 4 )); then
  summary=$(echo "$report" | grep -E "^(Functions|Variables) changes summary:")
  if echo "$summary" | grep -E "[1-9][0-9]* (Removed|Changed)" > /dev/null; then
    echo "ABI gate: existing interface changed (removed or changed entries above); fails."
    echo "Only new functions, new enum values and fields appended to the structs of"
    echo "abi/appendable.suppr are compatible: see docs/abi.md."
    exit 1
  fi
  echo "ABI gate: only additions (reported above); passes"
  exit 0
fi
echo "ABI gate: no change against the baseline"
