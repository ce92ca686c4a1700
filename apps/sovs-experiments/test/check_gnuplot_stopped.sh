#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# SIGTERM to the study while it waits for a gnuplot that never ends stops that gnuplot too, and the study says so
# with a failure exit status. A gnuplot that exits 0 without drawing fails the study, though the folder holds the
# figure of an earlier study.
# Usage: check_gnuplot_stopped.sh <sovs-experiments> <work dir>
exe=$1 dir=$2
. "$(dirname "$0")/check_common.sh"
mkdir -p "$dir/bin"
printf '#!/bin/sh\necho $$ >>"%s/gnuplot.pid"\nexec sleep 1000\n' "$dir" >"$dir/bin/gnuplot"
chmod +x "$dir/bin/gnuplot"
PATH="$dir/bin:$PATH" "$exe" --scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 0.5 --quiet \
  --out "$dir/out" 2>"$dir/study.err" &
pid=$!
waitForFile "$dir/gnuplot.pid" $pid gnuplot
kill -s TERM $pid
wait $pid
rc=$?
[ $rc -ne 0 ] || fail "exit status 0 after SIGTERM"
grep -q "gnuplot failed to write .*stopped after an interruption" "$dir/study.err" ||
  fail "no message: $(cat "$dir/study.err")"
for child in $(cat "$dir/gnuplot.pid"); do
  if kill -0 "$child" 2>/dev/null && ! grep -q '^State:.*Z' "/proc/$child/status" 2>/dev/null; then
    kill "$child"
    fail "gnuplot ($child) is still running"
  fi
done
echo "SIGTERM: exit status $rc, every gnuplot stopped: $(cat "$dir/study.err")"

one_run="--scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 0.5 --quiet --out $dir/stale"
"$exe" $one_run || fail "the study with gnuplot failed"
[ -s "$dir/stale/fig2-fixed-L1.png" ] || fail "no figure drawn by gnuplot"
mkdir -p "$dir/bin-draws-nothing"
printf '#!/bin/sh\ncat >/dev/null\nexit 0\n' >"$dir/bin-draws-nothing/gnuplot"
chmod +x "$dir/bin-draws-nothing/gnuplot"
PATH="$dir/bin-draws-nothing:$PATH" "$exe" $one_run 2>"$dir/stale.err" && fail "a gnuplot that draws nothing passed"
grep -q "gnuplot failed to write '$dir/stale/fig[23]-[A-Za-z0-9-]*\.png'" "$dir/stale.err" || fail "no message: $(cat "$dir/stale.err")"
echo "a gnuplot that draws nothing: $(cat "$dir/stale.err")"
