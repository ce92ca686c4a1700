#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The large-rotation scenario, SO with theta u and with the quaternion, noise-free and 0.2 s long:
# - the inverse kinematics puts the camera on each start: the first row of each time series has the rotation error
#   A deg (to 1e-6 deg) and Table I's translation error (to 1e-6 m);
# - a_w_peak in metrics.csv: at rest the first command is kp A for theta u and kp 2 tan(A/2) for the quaternion,
#   and with theta u the angular acceleration is largest at t = 0 (the PD along a fixed axis), so the theta u runs
#   give kp A to 1e-4 relative (metrics.csv prints 6 digits), the quaternion runs at least kp 2 tan(A/2);
# - report.md has the section on the rotation feature, its checks and its verdict.
# Usage: check_large_rotation.sh <sovs-experiments> <work dir>
exe=$1 dir=$2
. "$(dirname "$0")/check_common.sh"
"$exe" --scenario large-rotation --controller SO --noise 0 --duration 0.2 --no-plots --quiet --out "$dir" ||
  fail "sovs-experiments failed"
# The value of column NAME in the data row ROW (1: the first) of a CSV file.
value() {
  awk -F, -v name="$2" -v row="$3" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
                                    NR == row + 1 { print $col[name]; exit }' "$1"
}
for angle in 90 150 170 179; do
  for feature in T1 L1; do
    run=large-rotation-${angle}_SO_${feature}_Lv_noise0_seed1
    [ -f "$dir/$run.csv" ] || fail "no time series $run.csv"
    err_t=$(value "$dir/$run.csv" err_t 1) err_r=$(value "$dir/$run.csv" err_r 1)
    awk "BEGIN { exit !(($err_r - $angle) ^ 2 < 1e-12 && ($err_t - 0.626214021) ^ 2 < 1e-12) }" ||
      fail "$run starts $err_t m and $err_r deg from the goal, not 0.626214 m and $angle deg"
    a_w_peak=$(grep ",$run.csv\$" "$dir/metrics.csv" | awk -F, -v c="$(head -n 1 "$dir/metrics.csv" |
      tr , '\n' | grep -n '^a_w_peak$' | cut -d: -f1)" '{ print $c }')
    [ -n "$a_w_peak" ] || fail "metrics.csv has no a_w_peak for $run"
    if [ "$feature" = T1 ]; then
      awk "BEGIN { e = 11.56 * $angle * atan2(0, -1) / 180; exit !(($a_w_peak - e) ^ 2 < (1e-4 * e) ^ 2) }" ||
        fail "$run: peak angular acceleration $a_w_peak rad/s^2, not kp A"
    else
      awk "BEGIN { h = $angle * atan2(0, -1) / 360; e = 2 * 11.56 * sin(h) / cos(h); exit !($a_w_peak >= e * (1 - 1e-4)) }" ||
        fail "$run: peak angular acceleration $a_w_peak rad/s^2, below kp 2 tan(A/2)"
    fi
    echo "$run: starts $err_t m and $err_r deg from the goal; peak angular acceleration $a_w_peak rad/s^2"
  done
done
for part in "## The rotation feature" "### Checks (170 and 179 deg" "### Verdict"; do
  grep -q "^$part" "$dir/report.md" || fail "report.md has no '$part'"
done
echo "large-rotation: every start reached, a_w_peak as the closed forms"
