#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# sovs-video and its ffmpeg: SIGTERM to sovs-video while its ffmpeg never reads stops both, with an error message
# and a failure exit status; a read-only folder is reported as such (run as an unprivileged user when run as root,
# for whom no folder is read-only).
# Usage: check_video_children.sh <sovs-video> <work dir of make_video_inputs.sh>
set -u
exe=$1 dir=$2
fail() {
  echo "FAIL: $*"
  exit 1
}
csv="$dir/run/fixed-L1_SO_L1_Lv_noise0_seed1.csv"

rm -f "$dir/ffmpeg.pid"
PATH="$dir/bin-never-reads:$PATH" "$exe" "$csv" 2>"$dir/sigterm.err" &
pid=$!
waited=0
until [ -s "$dir/ffmpeg.pid" ]; do
  [ $waited -lt 600 ] || { kill $pid; fail "ffmpeg was not started within 60 s"; }
  sleep 0.1
  waited=$((waited + 1))
done
child=$(cat "$dir/ffmpeg.pid")
kill -s TERM $pid
wait $pid
rc=$?
[ $rc -ne 0 ] || fail "exit status 0 after SIGTERM"
grep -q "stopped after an interruption" "$dir/sigterm.err" || fail "no message: $(cat "$dir/sigterm.err")"
if kill -0 "$child" 2>/dev/null && ! grep -q '^State:.*Z' "/proc/$child/status" 2>/dev/null; then
  kill "$child"
  fail "the ffmpeg program ($child) is still running"
fi
echo "SIGTERM: sovs-video exit status $rc, ffmpeg stopped: $(cat "$dir/sigterm.err")"

ro="$dir/read-only"
mkdir -p "$ro"
cp "$csv" "$ro/"
chmod 755 "$dir" "$dir/run"
chmod 555 "$ro"
as_user=""
[ "$(id -u)" -ne 0 ] || as_user="setpriv --reuid=65534 --regid=65534 --clear-groups"
$as_user "$exe" "$ro/fixed-L1_SO_L1_Lv_noise0_seed1.csv" 2>"$dir/read-only.err"
rc=$?
[ $rc -eq 1 ] || fail "read-only folder: exit status $rc, expected 1"
grep -q "cannot write '$ro/fixed-L1_SO_L1_Lv_noise0_seed1.mp4' (Permission denied)" "$dir/read-only.err" ||
  fail "read-only folder: $(cat "$dir/read-only.err")"
echo "read-only folder: $(cat "$dir/read-only.err")"
