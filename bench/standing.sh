#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Where the engine stands: the table of docs/performance.md ("Where it
# stands"), regenerated.
#
#   bench/standing.sh [--runs K] [--seconds S] [--no-callgrind] BUILD
#
# BUILD is a CMake build directory (Release). The drivers (gg_bench,
# gg_bench_fixed) are compiled from this tree's bench/ against BUILD's
# library, as bench/compare.sh does. Each gg_bench case runs K times
# (default 3) for S seconds of CPU time (gg_bench --cpu, default 1.5); the
# table gives the best and the median. Then, unless --no-callgrind, the
# instructions of gg_bench_fixed on the fixed work compare.sh counts
# (valgrind --tool=callgrind: deterministic, about a minute each). Prints
# markdown on standard output; takes about 2 minutes, 6 with callgrind.
set -euo pipefail

runs=3
seconds=1.5
callgrind=1
while [ $# -gt 1 ]; do
    case $1 in
        --runs) runs=$2; shift 2 ;;
        --seconds) seconds=$2; shift 2 ;;
        --no-callgrind) callgrind=0; shift ;;
        *) echo "unknown option $1" >&2; exit 2 ;;
    esac
done
[ $# -eq 1 ] || { sed -n '3,16p' "$0"; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "$1" && pwd)
src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")
[ -n "$src" ] && [ -e "$build/libgranulargas.so" ] || { echo "$1: not a granulargas build" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for d in bench_engine:gg_bench bench_fixed_work:gg_bench_fixed; do
    cc -std=c99 -O2 -I"$src/include" -I"$build/include" -I"$here" "$here/${d%%:*}.c" \
       -L"$build" -lgranulargas -lm -Wl,-rpath,"$build" -o "$work/${d##*:}"
done

# case, what it is, target (or -)
cases=(
    "elastic-1000-0.16|free elastic gas, N = 10^3, phi = 0.16|-"
    "elastic-10000-0.16|free elastic gas, N = 10^4, phi = 0.16|-"
    "elastic-100000-0.16|free elastic gas, N = 10^5, phi = 0.16|2e6 collisions/s"
    "elastic-1000-0.5|free elastic gas, N = 10^3, phi = 0.5|-"
    "elastic-10000-0.5|free elastic gas, N = 10^4, phi = 0.5|-"
    "elastic-100000-0.5|free elastic gas, N = 10^5, phi = 0.5|2e6 collisions/s"
    "driven-fig1-1024-0.002|Fig. 1 system, N = 1024, T = 0.002|6 ns per disk per kick"
    "driven-fig6corner-1024-0.0001|Fig. 6 corner, N = 1024, T = 1e-4|6 ns per disk per kick"
    "driven-fig1-10000-0.002|Fig. 1 drive, unit box, N = 10^4, T = 0.002|-"
    "driven-wide-100000-0.002|Fig. 1 system, box grown with N, N = 10^5, T = 0.002|10 ns per disk per kick"
    "driven-fig1-100000-0.002|Fig. 1 drive, unit box, N = 10^5, T = 0.002|10 ns per disk per kick"
)

stats() { sort -g | awk '{v[NR]=$1} END{m=(NR%2)?v[(NR+1)/2]:(v[NR/2]+v[NR/2+1])/2; printf "%s %s %s\n", v[1], m, v[NR]}'; }

echo "granulargas $(sed -n 's/.*GG_VERSION_STRING "\(.*\)".*/\1/p' "$build/include/granulargas/version.h"),"\
     "source $(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo '?'), $(date -u +%Y-%m-%d);" \
     "gg_bench --cpu --seconds $seconds, best and median of $runs runs, one core"
echo
echo "| case | measured (best, median) | per second of CPU | target |"
echo "|---|---|---|---|"
for entry in "${cases[@]}"; do
    IFS='|' read -r name what target <<< "$entry"
    : > "$work/cost"
    : > "$work/rate"
    for ((k = 0; k < runs; ++k)); do
        line=$(nice -n 10 "$work/gg_bench" --cpu --seconds "$seconds" --case "$name")
        # elastic: columns 4 collisions/s, 5 ns per collision;
        # driven: columns 4 simulated time per s, 5 ns per disk per kick
        echo "$line" | awk '{print $5}' >> "$work/cost"
        echo "$line" | awk '{print $4}' >> "$work/rate"
    done
    read -r best median _ < <(stats < "$work/cost")
    read -r _ rate_median rate_best < <(stats < "$work/rate")
    if [[ $name == elastic-* ]]; then
        printf "| %s | %.0f, %.0f ns per collision | %.3g, %.3g collisions | %s |\n" \
            "$what" "$best" "$median" "$rate_best" "$rate_median" "$target"
    else
        printf "| %s | %.1f, %.1f ns per disk per kick | %.3g, %.3g time units | %s |\n" \
            "$what" "$best" "$median" "$rate_best" "$rate_median" "$target"
    fi
done

if [ "$callgrind" = 1 ]; then
    echo
    echo "| fixed work (gg_bench_fixed) | instructions (callgrind) |"
    echo "|---|---|"
    for f in "elastic 2000 0.16 300000" "elastic 2000 0.5 300000" "driven 1024 0.002 10" "driven 1024 0.0001 1"; do
        # shellcheck disable=SC2086
        n=$(nice -n 10 valgrind --tool=callgrind --callgrind-out-file=/dev/null "$work/gg_bench_fixed" $f 2>&1 >/dev/null |
            sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
        printf "| %s | %s |\n" "$f" "$n"
    done
fi
