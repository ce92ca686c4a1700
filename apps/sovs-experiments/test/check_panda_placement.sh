#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The Panda's section III placement (a half turn about x, then a translation; data/franka_emika_panda.md) lets its
# noise-free PBVS runs of fixed-L1 and fixed-L2 converge with ok = 1 and no limit reached; the file with the
# translation alone, as its section IV scenes have, does not (a joint stop or the speed limit is reached). A placement
# numeric with a value not finite is refused, the message naming the file, the numeric and the value. The report
# states both placements with the plant.
# Usage: check_panda_placement.sh <sovs-experiments> <Panda model> <work dir>
exe=$1 model=$2 dir=$3
. "$(dirname "$0")/check_common.sh"
mkdir -p "$dir"
grep -q '<numeric name="sovs_scene_placement_section_iii"' "$model" || fail "no sovs_scene_placement_section_iii in $model"
# ok = 1 on every row of metrics.csv (the ok column, before the note, which may hold commas).
okRows() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next } { n++; if ($col["ok"] == 1) ok++ }
    END { print ok + 0 " " n + 0 }' "$1"
}
"$exe" --robot "$model" --scenario fixed-L1,fixed-L2 --noise 0 --no-plots --quiet --out "$dir/placed" \
  >"$dir/stdout" 2>"$dir/stderr" || fail "sovs-experiments exited with $?: $(cat "$dir/stderr")"
[ "$(okRows "$dir/placed/metrics.csv")" = "8 8" ] || fail "placed: $(okRows "$dir/placed/metrics.csv") ok: $(cat "$dir/placed/metrics.csv")"
grep -qF "scenes placed by (0, 0.1, -0.2) m, (0, 0, 0) deg, those of Table I by (0.45, 0.35, 1.5) m, (180, 0, 0) deg" \
  "$dir/placed/report.md" || fail "the report does not state the placements: $(grep '^Plant' "$dir/placed/report.md")"
grep -v 'sovs_scene_placement_section_iii' "$model" >"$dir/translated.xml" || fail "cannot copy $model"
# Each of these runs reaches its first limit within 1.3 s (data/franka_emika_panda.md): 2 s of each show it.
"$exe" --robot "$dir/translated.xml" --scenario fixed-L1,fixed-L2 --noise 0 --duration 2 --no-plots --quiet \
  --out "$dir/translated" \
  >"$dir/stdout1" 2>"$dir/stderr1" || fail "sovs-experiments exited with $?: $(cat "$dir/stderr1")"
set -- $(okRows "$dir/translated/metrics.csv")
[ "$2" = 8 ] && [ "$1" -lt 8 ] || fail "translated only: $1 of $2 ok"
[ "$(grep -c 'joint range\|speed limit' "$dir/translated/metrics.csv")" = 8 ] ||
  fail "translated only: not every run reached a limit: $(cat "$dir/translated/metrics.csv")"
sed 's|<numeric name="sovs_scene_placement_section_iii" data="[^"]*"/>|<numeric name="sovs_scene_placement_section_iii" data="0.45 0.35 1.5 180 nan 0"/>|' \
  "$model" >"$dir/undefined.xml" || fail "cannot copy $model"
if "$exe" --robot "$dir/undefined.xml" --scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 0.1 --no-plots \
  --quiet --out "$dir/undefined" >"$dir/stdout2" 2>"$dir/stderr2"; then
  fail "a placement holding nan was accepted"
fi
for part in "$dir/undefined.xml" sovs_scene_placement_section_iii "nan (value 5)"; do
  grep -qF "$part" "$dir/stderr2" || fail "the refusal does not name $part: $(cat "$dir/stderr2")"
done
echo "placed: 8 of 8 ok; translated only: $1 of 8 ok"
