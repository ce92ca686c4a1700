#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# --pose-filter puts the pose filter in front of FO and of SO (L v - s*-dot) on the noisy tracking run. The torque
# then varies much less: on 2 s runs with seed 2, FO 33.0 -> 17.0 N m/s and SO 26.3 -> 15.4 N m/s (ratios 0.52 and
# 0.58); the bound 0.75 fails when the filter is not applied (ratio 1). The filter adds no lag that the tracking error
# would show: 41.1 -> 40.9 mm and 56.6 -> 56.6 mm, bound 1.1 times.
# Usage: check_pose_filter.sh <sovs-experiments> <work dir>
exe=$1 dir=$2
. "$(dirname "$0")/check_common.sh"
for run in plain filtered; do
  extra=""
  [ $run = filtered ] && extra=--pose-filter
  "$exe" --scenario tracking-L2 --controller FO,SO --edot Lv-sd --noise 1 --seed 2 --duration 2 --no-plots --quiet \
    $extra --out "$dir/$run" || fail "sovs-experiments failed in the $run run"
done
# controller, rms_err_t and tau_tv of each row, found by the header's names.
figures() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
           { print $col["controller"], $col["rms_err_t"], $col["tau_tv"] }' "$1"
}
figures "$dir/plain/metrics.csv" >"$dir/plain.txt"
figures "$dir/filtered/metrics.csv" >"$dir/filtered.txt"
[ "$(wc -l <"$dir/plain.txt")" -eq 2 ] || fail "expected 2 runs without the filter"
[ "$(wc -l <"$dir/filtered.txt")" -eq 2 ] || fail "expected 2 runs with the filter"
paste -d' ' "$dir/plain.txt" "$dir/filtered.txt" | awk '
  { printf "%s: tau_tv %.4g -> %.4g N m/s, RMS %.4g -> %.4g mm\n", $1, $3, $6, 1000 * $2, 1000 * $5
    if ($1 != $4) { print "FAIL: rows in another order"; bad = 1 }
    if (!($6 < 0.75 * $3)) { print "FAIL: " $1 " torque variation not reduced by the pose filter"; bad = 1 }
    if (!($5 <= 1.1 * $2)) { print "FAIL: " $1 " tracking error grew with the pose filter"; bad = 1 } }
  END { exit bad }' || exit 1
echo "pose filter checks passed"
