#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# What two cores give at all, in the same minutes as the threaded engine:
# per round, one replica alone, two at once (independent processes: the
# wall seconds of each and of the pair), then one simulation on 1 and 2
# threads (gg_bench_threads' own alternation). Each process's line is its
# wall, user and system seconds: user + system over wall is the share of a
# core it had, which the machine's drift does not blur as it blurs the
# wall time from one round to the next.
#   bench/replicas_pair.sh BUILD N PERIODS ROUNDS OUT
set -eu
B=$1/bench/gg_bench_threads
N=$2; P=$3; R=$4; OUT=$5
: > $OUT
t() { /usr/bin/time -f "%e %U %S" -o $1 $B --keyed --threads 1 --periods $P --blocks 4 $N > /dev/null 2>&1; }
for r in $(seq 1 $R); do
  t /tmp/ceil_s; echo "alone $(cat /tmp/ceil_s)" >> $OUT
  s=$(date +%s.%N); t /tmp/ceil_a & t /tmp/ceil_b & wait; e=$(date +%s.%N)
  echo "pair $(cat /tmp/ceil_a) / $(cat /tmp/ceil_b) / $(echo "$e - $s" | bc)" >> $OUT
  $B --keyed --threads 2 --periods $P --blocks 4 $N 2>&1 | grep "wall ns/disk/period: 1 thread" | sed 's/^ */threads /' >> $OUT
done
