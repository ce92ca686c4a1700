#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The report names the runs that passed closer than sigma_min 0.02 to a singularity of the camera Jacobian, and only
# those: on the UR5e, fixed-L2's first-order run swings the arm through a singularity within its first second, while
# fixed-L1's second-order run stays well conditioned. A study with no such run has no such section (the Gen3's
# default study, whose report the recorded checksums fix).
# Usage: check_near_singular.sh <sovs-experiments> <work dir>
exe=$1 dir=$2
. "$(dirname "$0")/check_common.sh"
mkdir -p "$dir"
"$exe" --robot ur5e --scenario fixed-L1,fixed-L2 --controller FO,SO --edot Lv --noise 0 --duration 1.2 --no-plots \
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
sed -n '/^## Runs that passed near a singularity$/,/^## /p' "$report" | sed -n 's/^- \([^:]*\): sigma min .*/\1/p' \
  >"$dir/listed"
cmp -s "$dir/expected" "$dir/listed" || fail "report.md lists $(cat "$dir/listed"), metrics.csv gives $(cat "$dir/expected")"
# With only well-conditioned runs, no section.
"$exe" --robot ur5e --scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 0.5 --no-plots --quiet \
  --out "$dir/out1" >"$dir/stdout1" 2>"$dir/stderr1" || fail "sovs-experiments exited with $?: $(cat "$dir/stderr1")"
grep -q "near a singularity" "$dir/out1/report.md" && fail "a report without near-singular runs names some"
echo "near-singular runs named: $(tr '\n' ' ' <"$dir/listed")"
