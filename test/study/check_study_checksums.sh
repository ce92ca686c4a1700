#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# scripts/check-study-checksums: a recorded folder checks equal; a changed byte, a missing file, a bad checksum list
# and a folder that is not a study's are named, with exit status 1 or 2; the repository's list names the default
# study's metrics.csv, report.md and 224 run CSVs. Usage: check_study_checksums.sh <source dir> <work dir>
set -u
src=$1 dir=$2
check="$src/scripts/check-study-checksums"
fail() {
  echo "FAIL: $*"
  exit 1
}
expect() { # expect <status> <text in the output> <arguments...>
  want=$1 text=$2
  shift 2
  out=$(python3 "$check" "$@" 2>&1)
  rc=$?
  [ "$rc" -eq "$want" ] || fail "check-study-checksums $*: exit status $rc, expected $want ($out)"
  echo "$out" | grep -qF -- "$text" || fail "check-study-checksums $*: expected '$text', got '$out'"
}
rm -rf "$dir"
mkdir -p "$dir/s" "$dir/not-a-study"
printf 'scenario,csv\nfixed-L1,r1.csv\nfixed-L2,r2.csv\n' >"$dir/s/metrics.csv"
printf 'time,err_t\n0,0.5\n' >"$dir/s/r1.csv"
printf 'time,err_t\n0,0.4\n' >"$dir/s/r2.csv"
printf '# Report\n' >"$dir/s/report.md"
printf 'set term png\n' >"$dir/s/fig.gp"
python3 "$check" --record "$dir/s" >"$dir/list" || fail "--record exit status $?"
[ "$(wc -l <"$dir/list")" -eq 4 ] || fail "--record listed $(wc -l <"$dir/list") files, expected 4 (no .gp)"
expect 0 "4 recorded files checked: 4 equal, 0 differ or are missing; 0 files not recorded" "$dir/s" "$dir/list"
printf 'time,err_t\n0,0.6\n' >"$dir/s/r2.csv"
expect 1 "r2.csv differs" "$dir/s" "$dir/list"
printf 'time,err_t\n0,0.4\n' >"$dir/s/r2.csv"
rm "$dir/s/report.md"
expect 1 "report.md is missing" "$dir/s" "$dir/list"
printf '# Report\n' >"$dir/s/report.md"
printf 'time\n' >"$dir/s/r3.csv"
expect 0 "1 files not recorded (r3.csv)" "$dir/s" "$dir/list"
printf 'abc  r1.csv\n' >"$dir/bad-list"
expect 2 "line 1 is not '<64 hex digits>  <file name>': 'abc  r1.csv'" "$dir/s" "$dir/bad-list"
head -1 "$dir/list" >"$dir/twice"
head -1 "$dir/list" >>"$dir/twice"
expect 2 "line 2: '$(head -1 "$dir/list" | cut -c67-)' is listed twice" "$dir/s" "$dir/twice"
: >"$dir/empty"
expect 2 "lists no file" "$dir/s" "$dir/empty"
expect 2 "cannot read the checksums '$dir/none'" "$dir/s" "$dir/none"
expect 2 "has no metrics.csv: it is not the output folder of a study" "$dir/not-a-study" "$dir/list"
expect 2 "usage: check-study-checksums" "$dir/missing-folder"
expect 2 "usage: check-study-checksums" --bogus "$dir/s"
# The repository's list: the default study's metrics.csv, report.md and its 224 run CSVs.
list="$src/test/study/default-study.sha256"
[ "$(grep -c '_seed[0-9]*\.csv$' "$list")" -eq 224 ] || fail "$list does not list 224 run CSVs"
grep -q '  metrics\.csv$' "$list" || fail "$list does not list metrics.csv"
grep -q '  report\.md$' "$list" || fail "$list does not list report.md"
echo "check-study-checksums: all cases passed"
