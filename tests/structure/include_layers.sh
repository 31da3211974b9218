#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The include graph between the folders of src/ (or of another tree given
# with its own layers), and its direction.
#   tests/structure/include_layers.sh [SRC_DIR ["FOLDER=LAYER ..."]]
# prints every cross-folder arrow "from -> to" with the number of #include
# lines behind it, then checks that each arrow points down the layers
# below (a folder may include its own layer and the ones under it, and the
# public headers from anywhere), and exits 1 naming any arrow that points up.
# The program's library (programs/granulargas/lib) is checked with
#   "common=0 base=0 scene=1 replica=2 run=3 sweep=4 paper=5"
# (common: the one library header it compiles, src/common/regular_file.hpp).
#
#   6  capi                             the C boundary: shims, handles
#   5  measure                          measurements (observe through the C API)
#   4  config checkpoint observers      around the engine: in, saved, out
#   3  engine                           state and event loop
#   2  calendar collision drive init    what the engine is made of
#      species parallel
#   1  geometry rng analysis            plain tools
#   0  common                           failures, prefetch, inlining
set -euo pipefail
src=${1:-$(cd "$(dirname "$0")/../../src" && pwd)}
declare -A layer=([common]=0 [geometry]=1 [rng]=1 [analysis]=1 [calendar]=2 [collision]=2 [drive]=2
                  [init]=2 [species]=2 [parallel]=2 [engine]=3 [config]=4 [checkpoint]=4 [observers]=4 [measure]=5 [capi]=6)
if [ -n "${2:-}" ]; then
    layer=()
    for pair in $2; do layer[${pair%%=*}]=${pair#*=}; done
fi
arrows=$(cd "$src" && grep -H '^#include "' */*.hpp */*.cpp |
         sed -E 's|^([^/]+)/[^:]+:#include "([^/"]+)/.*|\1 \2|' |
         awk '$1 != $2' | sort | uniq -c | awk '{print $2, $3, $1}')
bad=0
echo "from -> to (#include lines)"
while read -r from to count; do
    mark=""
    if [ "$to" != granulargas ]; then
        if [ -z "${layer[$from]+x}" ] || [ -z "${layer[$to]+x}" ]; then
            mark="  <- folder not in the layer table"; bad=1
        elif [ "${layer[$to]}" -gt "${layer[$from]}" ]; then
            mark="  <- points up"; bad=1
        fi
    fi
    [ "$to" = granulargas ] && to="(public)"
    printf "  %-11s -> %-11s %3d%s\n" "$from" "$to" "$count" "$mark"
done <<< "$arrows"
[ "$bad" = 0 ] && echo "every arrow points down the layers" || echo "arrows pointing up: see above"
exit "$bad"
