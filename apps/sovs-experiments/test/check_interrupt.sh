#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Stops sovs-experiments with a signal once its first run has its metrics row, then checks what it leaves: the exit
# status 128 + signal, no half-written time series (*.part), a metrics row for every time series, and a report that
# says the study was interrupted and names every run it did not make.
# Usage: check_interrupt.sh <sovs-experiments> <work dir> <signal name> <expected exit status> <jobs>
exe=$1 dir=$2 sig=$3 expected=$4 jobs=$5
. "$(dirname "$0")/check_common.sh"
args="--scenario fixed-L1,fixed-L2 --seeds 20 --no-plots --quiet --out $dir"
mkdir -p "$dir"
"$exe" $args --list >"$dir.planned" || fail "--list failed"
"$exe" $args --jobs "$jobs" &
pid=$!
waited=0
until [ -f "$dir/metrics.csv" ] && [ "$(wc -l <"$dir/metrics.csv")" -ge 2 ]; do
  kill -0 $pid 2>/dev/null || fail "the study ended before a run was finished"
  [ $waited -lt 6000 ] || { kill $pid; fail "no run finished within 600 s"; }
  sleep 0.1
  waited=$((waited + 1))
done
kill -s "$sig" $pid
wait $pid
rc=$?
[ $rc -eq "$expected" ] || fail "exit status $rc, expected $expected"

[ -z "$(find "$dir" -name '*.part')" ] || fail "half-written time series left: $(find "$dir" -name '*.part')"
for csv in "$dir"/*.csv; do
  name=$(basename "$csv")
  [ "$name" = metrics.csv ] && continue
  grep -q ",$name\$" "$dir/metrics.csv" || fail "$name has no row in metrics.csv"
done
grep -q "The study was interrupted" "$dir/report.md" || fail "report.md does not say the study was interrupted"
missing=0
while read -r run; do
  grep -q ",$run.csv\$" "$dir/metrics.csv" && continue
  missing=$((missing + 1))
  grep "The study was interrupted" "$dir/report.md" | grep -q "$run" || fail "report.md does not name the missing $run"
done <"$dir.planned"
[ $missing -gt 0 ] || fail "every run was made: the signal came too late to test anything"
echo "interrupted by SIG$sig: $missing of $(wc -l <"$dir.planned") runs missing, all named in report.md"
