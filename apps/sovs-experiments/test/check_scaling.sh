#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The outputs of a study do not depend on how it is made. Usage: check_scaling.sh <sovs-experiments> <work dir> MODE
#   jobs:  --jobs 1 and --jobs 3 write byte-identical metrics.csv, run CSVs and report.md;
#   shard: three shards run by GNU parallel, then --merge, by the recipe of doc/scaling.md, give the unsharded
#          metrics.csv, run CSVs and report.md byte for byte;
#          --merge refuses shards given twice, missing or changed, a time series that is not the shard's file
#          (random bytes, a link), and a folder a plain study reused; folders named with quotes and spaces merge;
#   sweep: --sweep so-kp=4,16 makes each run for each value, with the value in the run id, as the first metrics
#          column and in the report's sweep table, and the value acts.
exe=$1 dir=$2 mode=$3
. "$(dirname "$0")/check_common.sh"
# Both sections (torque-level and vision), noise-free and noisy, two seeds: 13 runs of 1 s.
study="--scenario fixed-L2,tracking-L2,real-L1 --controller FO,SO --edot Lv,fd --noise 0,1 --seeds 2 --duration 1"
mkdir -p "$dir"

same() { # same <dir a> <dir b> <files...>: byte-identical files
  a=$1 b=$2
  shift 2
  for f in "$@"; do
    [ -f "$b/$f" ] || fail "$b has no $f"
    cmp -s "$a/$f" "$b/$f" || fail "$f differs between $a and $b"
  done
}
series() { # the run CSVs of a folder
  (cd "$1" && ls | grep '\.csv$' | grep -v '^metrics\.csv$')
}

reference() { # the study with one job, into $dir/one; n: its number of runs
  "$exe" $study --no-plots --quiet --jobs 1 --out "$dir/one" || fail "the --jobs 1 study failed"
  n=$(series "$dir/one" | wc -l)
  [ "$n" -ge 10 ] || fail "expected at least 10 run CSVs, got $n"
}

case $mode in
jobs)
  reference
  "$exe" $study --no-plots --quiet --jobs 3 --out "$dir/three" || fail "the --jobs 3 study failed"
  same "$dir/one" "$dir/three" metrics.csv report.md $(series "$dir/one")
  [ "$(series "$dir/three" | wc -l)" -eq "$n" ] || fail "--jobs 3 wrote another number of run CSVs"
  echo "--jobs 1 and --jobs 3: metrics.csv, report.md and $n run CSVs byte-identical"
  ;;
shard)
  command -v parallel >/dev/null || fail "GNU parallel is not installed (Debian package parallel)"
  reference
  # The GNU parallel recipe of doc/scaling.md, here on this machine alone (nodes ':'), the study without figures.
  nodes=: shards=3 study="$study --no-plots"
  (
    cd "$dir" && PATH="$(dirname "$exe"):$PATH" || exit 1
    # recipe gnu-parallel: begin (doc/scaling.md, word for word)
    parallel -j1 --sshlogin "$nodes" --return results/shard{} --cleanup \
      sovs-experiments $study --quiet --shard {}/"$shards" --out results/shard{} ::: $(seq "$shards")
    sovs-experiments --merge results/shard* --out results/all
    # recipe gnu-parallel: end
  ) || fail "the GNU parallel recipe of doc/scaling.md failed"
  res=$dir/results
  total=0
  for k in 1 2 3; do
    total=$((total + $(series "$res/shard$k" | wc -l)))
  done
  [ "$total" -eq "$n" ] || fail "the shards made $total runs, the study $n"
  same "$dir/one" "$res/all" metrics.csv report.md $(series "$dir/one")
  [ "$(series "$res/all" | wc -l)" -eq "$n" ] || fail "the merge holds another number of run CSVs"
  grep -q "## Claims of the paper" "$res/all/report.md" || fail "the merge wrote no report"
  grep -q "interrupted" "$res/all/report.md" && fail "the merged report says the study was interrupted"

  refused() { # refused <expected message> <arguments...>
    expected=$1
    shift
    out=$("$exe" --no-plots --quiet --out "$dir/refused" "$@" 2>&1)
    rc=$?
    [ "$rc" -eq 1 ] || fail "--merge $*: exit status $rc, expected 1 ($out)"
    echo "$out" | grep -qF -- "$expected" || fail "--merge $*: expected '$expected', got '$out'"
    [ -e "$dir/refused" ] && fail "--merge $* was refused but wrote into --out"
  }
  refused "'$res/shard2' and '$res/shard2' are the same folder, given twice" \
    --merge "$res/shard1" "$res/shard2" "$res/shard2" "$res/shard3"
  refused "'$res/shard2' and '$res/./shard2/' are the same folder, given twice" \
    --merge "$res/shard1" "$res/shard2" "$res/./shard2/" "$res/shard3"
  refused "missing shard 3/3 of the 3" --merge "$res/shard1" "$res/shard2"
  refused "'$dir/one' has no shard.txt" --merge "$dir/one"
  cp -r "$res/shard2" "$dir/cut"
  head -n 2 "$res/shard2/metrics.csv" >"$dir/cut/metrics.csv"
  refused "'$dir/cut/metrics.csv' does not match its size and hash in '$dir/cut/shard.txt'" \
    --merge "$res/shard1" "$dir/cut" "$res/shard3"
  refused "--merge takes the study from the shards' shard.txt" --merge "$res/shard1" --scenario fixed-L2
  refused "--shard does not go with --merge" --merge "$res/shard1" "$res/shard2" "$res/shard3" --shard 1/3
  # A time series of random bytes, a link to /dev/full, a dangling link: refused naming the file.
  first=$(series "$res/shard1" | head -n 1)
  cp -r "$res/shard1" "$dir/bad"
  head -c 4096 /dev/urandom >"$dir/bad/$first"
  refused "'$dir/bad/$first'" --merge "$dir/bad" "$res/shard2" "$res/shard3"
  ln -sf /dev/full "$dir/bad/$first"
  refused "'$dir/bad/$first' is a symbolic link" --merge "$dir/bad" "$res/shard2" "$res/shard3"
  ln -sf "$dir/nowhere.csv" "$dir/bad/$first"
  refused "'$dir/bad/$first' is a symbolic link" --merge "$dir/bad" "$res/shard2" "$res/shard3"
  # A plain study into a shard's folder removes what the shard wrote there: no stale manifest or time series.
  cp -r "$res/shard1" "$dir/reused"
  echo "kept" >"$dir/reused/notes.txt"
  "$exe" --scenario fixed-L2 --controller SO --edot Lv --noise 0 --duration 0.2 --no-plots --quiet \
    --out "$dir/reused" || fail "the study into a shard's folder failed"
  [ -e "$dir/reused/shard.txt" ] && fail "a plain study kept the shard.txt of an earlier shard"
  [ "$(series "$dir/reused")" = "fixed-L2_SO_L2_Lv_noise0_seed1.csv" ] ||
    fail "a plain study kept the time series of an earlier one: $(series "$dir/reused")"
  [ "$(cat "$dir/reused/notes.txt")" = "kept" ] || fail "a plain study removed a file it does not write"
  refused "'$dir/reused' has no shard.txt" --merge "$dir/reused" "$res/shard2" "$res/shard3"
  # Folders whose names hold a quote and spaces.
  cp -r "$res/shard1" "$dir/it's shard 1"
  "$exe" --merge "$dir/it's shard 1" "$res/shard2" "$res/shard3" --no-plots --quiet --out "$dir/merged 'q'" ||
    fail "--merge from a folder named with a quote failed"
  same "$dir/one" "$dir/merged 'q'" metrics.csv report.md $(series "$dir/one")
  echo "3 shards by GNU parallel, merged: metrics.csv, report.md and $n run CSVs byte-identical to the unsharded study"
  ;;
sweep)
  one="--scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 2 --no-plots --quiet"
  "$exe" $one --sweep so-kp=4,16,4.0 --out "$dir/sweep" || fail "the sweep failed"
  head -n 1 "$dir/sweep/metrics.csv" | grep -q '^so-kp,scenario,' || fail "metrics.csv has no so-kp first column"
  [ "$(wc -l <"$dir/sweep/metrics.csv")" -eq 3 ] || fail "expected one row per distinct value (4, 16)"
  row4=$(grep '^4,' "$dir/sweep/metrics.csv") || fail "no row for so-kp 4"
  row16=$(grep '^16,' "$dir/sweep/metrics.csv") || fail "no row for so-kp 16"
  echo "$row4" | grep -q ',fixed-L1_SO_L1_Lv_noise0_seed1_so-kp4\.csv$' || fail "the run id has no so-kp4: $row4"
  [ -f "$dir/sweep/fixed-L1_SO_L1_Lv_noise0_seed1_so-kp16.csv" ] || fail "no time series for so-kp 16"
  # The final error after 2 s: the stiffer gain is closer to the goal.
  e4=$(echo "$row4" | cut -d, -f9) e16=$(echo "$row16" | cut -d, -f9)
  awk "BEGIN { exit !($e16 < $e4) }" || fail "so-kp 16 did not end closer than so-kp 4 ($e16 m against $e4 m)"
  grep -q "## Sweep of --so-kp" "$dir/sweep/report.md" || fail "report.md has no sweep table"
  grep -q "^| 16 | SO | 1 |" "$dir/sweep/report.md" || fail "the sweep table has no row for 16"
  grep -q "^--so-kp is swept: each run used the value in its id" "$dir/sweep/report.md" ||
    fail "report.md does not say that the SO kp it states is not the runs'"
  # Without a sweep the columns are those of the study.
  "$exe" $one --out "$dir/plain" || fail "the study without a sweep failed"
  head -n 1 "$dir/plain/metrics.csv" | grep -q '^scenario,' || fail "metrics.csv without a sweep has another first column"
  echo "sweep of so-kp over 4, 16: final position error $e4 m and $e16 m"
  ;;
*)
  fail "unknown mode $mode"
  ;;
esac
