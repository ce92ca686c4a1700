#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The report names the runs that passed closer than sigma_min 0.02 to a singularity of the camera Jacobian, and only
# those: the UR5e with its scenes placed at (0.2, 0.2, -0.5) m, near its base axis, swings through a singularity
# within the first second of fixed-L2's first-order run, while fixed-L1's second-order run stays well conditioned. A
# study with no such run has no such section (the UR5e at its own placement; the Gen3's default study, whose report
# the recorded checksums fix).
# Usage: check_near_singular.sh <sovs-experiments> <UR5e model> <work dir>
exe=$1 model=$2 dir=$3
. "$(dirname "$0")/check_common.sh"
mkdir -p "$dir"
sed 's|<numeric name="sovs_scene_placement" data="[^"]*"/>|<numeric name="sovs_scene_placement" data="0.2 0.2 -0.5"/>|' \
  "$model" >"$dir/ur5e-near-base.xml" || fail "cannot copy $model"
grep -q 'data="0.2 0.2 -0.5"' "$dir/ur5e-near-base.xml" || fail "no sovs_scene_placement in $model"
"$exe" --robot "$dir/ur5e-near-base.xml" --scenario fixed-L1,fixed-L2 --controller FO,SO --edot Lv --noise 0 --duration 1.2 --no-plots \
  --quiet --out "$dir/out" >"$dir/stdout" 2>"$dir/stderr" || fail "sovs-experiments exited with $?: $(cat "$dir/stderr")"
report=$dir/out/report.md
[ -s "$report" ] || fail "no report.md"
# The runs below 0.02 in metrics.csv (the columns before the note, which may hold commas), as the report must list
# them.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  $col["sigma_min_J"] >= 0 && $col["sigma_min_J"] < 0.02 {
    edot = $col["edot"] == "-" ? "" : "_" $col["edot"]
    print $col["scenario"] "_" $col["controller"] "_" $col["feature"] edot "_noise" $col["noise"] "_seed" $col["seed"] }' \
  "$dir/out/metrics.csv" >"$dir/expected" || fail "cannot read metrics.csv"
grep -q "^fixed-L2_FO_L2_noise0_seed1$" "$dir/expected" || fail "fixed-L2 FO did not pass near a singularity: $(cat "$dir/out/metrics.csv")"
grep -q "^fixed-L1_SO_L1_Lv_noise0_seed1$" "$dir/expected" && fail "fixed-L1 SO passed near a singularity"
grep -q "^## Runs that passed near a singularity$" "$report" || fail "report.md has no section of near-singular runs"
# The settings name the arm's posture range margin (0.1 in the UR5e's file).
grep -q "initial posture: best conditioned of 20 inverse-kinematics solutions (of those clear of the joint stops by 0.1 of each range, when any is);" "$report" ||
  fail "report.md does not give the posture range margin"
sed -n '/^## Runs that passed near a singularity$/,/^## /p' "$report" | sed -n 's/^- \([^:]*\): sigma min .*/\1/p' \
  >"$dir/listed"
cmp -s "$dir/expected" "$dir/listed" || fail "report.md lists $(cat "$dir/listed"), metrics.csv gives $(cat "$dir/expected")"
# With only well-conditioned runs, no section.
"$exe" --robot ur5e --scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 0.5 --no-plots --quiet \
  --out "$dir/out1" >"$dir/stdout1" 2>"$dir/stderr1" || fail "sovs-experiments exited with $?: $(cat "$dir/stderr1")"
grep -q "near a singularity" "$dir/out1/report.md" && fail "a report without near-singular runs names some"
echo "near-singular runs named: $(tr '\n' ' ' <"$dir/listed")"
