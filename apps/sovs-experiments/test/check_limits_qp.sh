#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# --limits-mode qp on the noise-free SO-IBVS run with G1 (3 s): the run stays within every limit of the plant
# (dq_peak_ratio <= 1, tau_peak_ratio <= 1, no limit reported, so no range end either) and converges; a corner that
# starts outside section IV's image (81 px above it) goes no further out (its smallest margin is its start's) and
# ends inside the image. The same run without the QP, made for the report's comparison, asks the joints for more
# than their speed limits (dq_peak_ratio > 1), so that the bounds above are the QP's doing. The report has the
# section with both runs, and constraints.csv counts the steps where a row acted. Last, a study of two such runs made
# in two shards and merged gives the constraints.csv and metrics.csv of the same study made at once.
# Usage: check_limits_qp.sh <sovs-experiments> <work dir>
exe=$1 dir=$2
. "$(dirname "$0")/check_common.sh"
"$exe" --scenario fixed-ibvs --feature G1 --noise 0 --duration 3 --limits-mode qp --no-plots --quiet --out "$dir" ||
  fail "sovs-experiments failed"
# The value of column $2 in the one run of the CSV file $1 (the column found by the header's names, before the note,
# whose commas are quoted), checked to be the run $3.
value() {
  awk -F, -v name="$2" -v run="$3" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    NR == 2 { if (("run" in col && $col["run"] != run) || ("feature" in col && $col["feature"] != "G1")) exit 1
              print $col[name] }' "$1" || fail "$1 is not the file of the run $3"
}
run=fixed-ibvs_SO_G1_Lv_noise0_seed1
[ "$(value "$dir/metrics.csv" ok $run)" = 1 ] || fail "the run with the QP reached a limit: $(value "$dir/metrics.csv" note $run)"
awk -v dq="$(value "$dir/metrics.csv" dq_peak_ratio $run)" -v tau="$(value "$dir/metrics.csv" tau_peak_ratio $run)" \
  -v t="$(value "$dir/metrics.csv" t_conv $run)" -v none="$(value "$dir/limits-none/metrics.csv" dq_peak_ratio $run)" \
  -v start="$(value "$dir/constraints.csv" start_image_margin_px $run)" \
  -v min="$(value "$dir/constraints.csv" min_image_margin_px $run)" \
  -v end="$(value "$dir/constraints.csv" final_image_margin_px $run)" \
  -v active="$(value "$dir/constraints.csv" active_steps $run)" 'BEGIN {
    printf "qp: dq peak %s, tau peak %s, t_conv %s s, margin %s / %s / %s px, %s active steps; none: dq peak %s\n",
      dq, tau, t, start, min, end, active, none
    if (!(dq <= 1 && tau <= 1)) { print "FAIL: a peak ratio above 1 with the QP"; bad = 1 }
    if (t == "" || !(t + 0 < 3)) { print "FAIL: the run with the QP did not converge"; bad = 1 }
    if (!(start < 0)) { print "FAIL: the corner was expected to start outside the image"; bad = 1 }
    if (!(min >= start - 1e-6)) { print "FAIL: a corner went further out than at the start"; bad = 1 }
    if (!(end > 0)) { print "FAIL: the corners did not enter the image"; bad = 1 }
    if (!(active > 0)) { print "FAIL: no row acted"; bad = 1 }
    if (!(none > 1)) { print "FAIL: without the QP the run was expected beyond the speed limit"; bad = 1 }
    exit bad }' || exit 1
grep -q "^## Within the arm's limits and the camera's view" "$dir/report.md" || fail "report.md has no limits section"
grep -q "^| $run | none | " "$dir/report.md" || fail "the limits section has no row without the QP"
grep -q "^| $run | qp | yes, " "$dir/report.md" || fail "the limits section has no converged row with the QP"
study="--scenario fixed-ibvs --feature G1,G3 --noise 0 --duration 1 --limits-mode qp --no-plots --quiet"
# $study is split into its words on purpose.
"$exe" $study --out "$dir/whole" || fail "the unsharded study failed"
for k in 1 2; do
  "$exe" $study --shard $k/2 --out "$dir/shard$k" || fail "shard $k/2 failed"
done
"$exe" --merge "$dir/shard1" "$dir/shard2" --out "$dir/merged" --no-plots --quiet || fail "the merge failed"
for f in constraints.csv metrics.csv; do
  cmp "$dir/whole/$f" "$dir/merged/$f" || fail "the merged $f is not the unsharded study's"
done
[ "$(wc -l <"$dir/merged/constraints.csv")" -eq 3 ] || fail "the merged constraints.csv has not two runs"
echo "limits qp checks passed"
