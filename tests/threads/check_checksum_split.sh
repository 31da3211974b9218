#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# gg_checksum with the kick's split passes forced (--split: every driven
# scene through the split code, even those too small to split on their own)
# on 1, 2 and 4 threads prints the lines of the plain serial run, bit for bit;
# and the split passes did run in every driven scene (the uniform kick in
# all but the Gaussian one, the predictions' scan in all).
#
#   check_checksum_split.sh GG_CHECKSUM [--quick]
set -euo pipefail
checksum=$1
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$checksum" "$@" | tail -n +2 > "$work/plain"
status=0
for t in 1 2 4; do
    "$checksum" "$@" --split --threads "$t" 2> "$work/passes-$t" | tail -n +2 > "$work/split-$t"
    if ! diff "$work/plain" "$work/split-$t" > "$work/diff-$t"; then
        echo "FAIL: --split --threads $t differs from the serial run (< serial, > split):"
        cat "$work/diff-$t"
        status=1
    fi
    # Lines "NAME split kicks=K scans=S", one per scene.
    if ! awk -v t="$t" '
        /^driven/ {
            driven++
            kicks = $0; sub(/.*kicks=/, "", kicks); sub(/ .*/, "", kicks)
            scans = $0; sub(/.*scans=/, "", scans)
            if (scans + 0 == 0) { print "FAIL: " t " threads: no split scan in: " $0; bad = 1 }
            if (kicks + 0 == 0 && $0 !~ /gauss/) { print "FAIL: " t " threads: no split kick in: " $0; bad = 1 }
        }
        END { if (driven < 8) { print "FAIL: " t " threads: " driven + 0 " driven scenes reported"; bad = 1 }
              exit bad }' "$work/passes-$t"; then
        status=1
    fi
done
[ "$status" = 0 ] && echo "gg_checksum --split on 1, 2 and 4 threads: $(wc -l < "$work/plain") scenes, the serial bits"
exit "$status"
