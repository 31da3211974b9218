#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Do two builds simulate the same steady state? gg_stats_check (stats_check.c)
# against each build's library, for the Fig. 1 system at R = 0.8 and 0.1:
# mean energy per disk (m = 2), collision rate and a2 over SEEDS independent
# seeds each, and each difference in units of its combined standard error.
#
#   bench/stats_check.sh [--seeds K] [--span S] BEFORE_BUILD AFTER_BUILD
set -euo pipefail
seeds=8
span=40
while [ $# -gt 2 ]; do
    case $1 in
        --seeds) seeds=$2; shift 2 ;;
        --span) span=$2; shift 2 ;;
        *) echo "unknown option $1" >&2; exit 2 ;;
    esac
done
[ $# -eq 2 ] || { sed -n '3,8p' "$0"; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source_of() { sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$1/CMakeCache.txt"; }
for x in A:$1 B:$2; do
    b=$(cd "${x#*:}" && pwd)
    src=$(source_of "$b")
    cc -std=c99 -O2 -I"$src/include" -I"$b/include" "$here/stats_check.c" -L"$b" -lgranulargas -lm \
       -Wl,-rpath,"$b" -o "$work/check-${x%%:*}"
done
for R in 0.8 0.1; do
    for x in A B; do nice -n 10 "$work/check-$x" "$R" "$seeds" 20 "$span" > "$work/out-$x-$R"; done
    echo "R = $R, $seeds seeds, 20 + $span time units (A = $1, B = $2)"
    join <(awk '$1=="mean"{print $2, $3, $4}' "$work/out-A-$R" | sort) \
         <(awk '$1=="mean"{print $2, $3, $4}' "$work/out-B-$R" | sort) |
        awk '{d=$4-$2; e=sqrt($3*$3+$5*$5); printf "  %-6s A %.6g +- %.2g   B %.6g +- %.2g   (B-A)/err %+.2f\n", $1, $2, $3, $4, $5, (e>0?d/e:0)}'
done
