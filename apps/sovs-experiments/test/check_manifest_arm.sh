#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# A shard's manifest records the arm and its model file when --robot names the plant, and has no such setting for the
# default Gen3 (whose manifest keeps its bytes).
# Usage: check_manifest_arm.sh <sovs-experiments> <work dir>
exe=$1 dir=$2
. "$(dirname "$0")/check_common.sh"
mkdir -p "$dir"
run="--scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 0.1 --no-plots --quiet --shard 1/1"
# shellcheck disable=SC2086
"$exe" --robot ur5e $run --out "$dir/ur5e" >"$dir/stdout" 2>"$dir/stderr" || fail "exit $?: $(cat "$dir/stderr")"
grep -q "^setting	arm	Universal Robots UR5e (.*/universal_robots_ur5e.xml)$" "$dir/ur5e/shard.txt" ||
  fail "the UR5e's manifest records no arm: $(grep '^setting' "$dir/ur5e/shard.txt")"
# shellcheck disable=SC2086
"$exe" $run --out "$dir/gen3" >"$dir/stdout" 2>"$dir/stderr" || fail "exit $?: $(cat "$dir/stderr")"
[ -s "$dir/gen3/shard.txt" ] || fail "no shard.txt for the Gen3"
grep -q "^setting	arm	" "$dir/gen3/shard.txt" && fail "the default Gen3's manifest records an arm"
echo "the manifest records the arm only when --robot names it"
