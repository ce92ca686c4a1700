#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# sovs-video and its ffmpeg: SIGTERM to sovs-video while its ffmpeg never reads stops both, with an error message
# and a failure exit status; a read-only folder is reported as such (run as an unprivileged user when run as root,
# for whom no folder is read-only). The same SIGTERM stops sovs-experiments --video, and an ffmpeg that exits 0
# without writing fails the study.
# Usage: check_video_children.sh <sovs-video> <sovs-experiments> <work dir of make_video_inputs.sh>
exe=$1 study=$2 dir=$3 keep_dir=1
. "$(dirname "$0")/check_common.sh"
csv="$dir/run/fixed-L1_SO_L1_Lv_noise0_seed1.csv"

# Runs "$@" with the ffmpeg that never reads, sends SIGTERM once that ffmpeg runs, and checks that both stop.
stopped() {
  what=$1
  shift
  rm -f "$dir/ffmpeg.pid"
  PATH="$dir/bin-never-reads:$PATH" "$@" 2>"$dir/sigterm.err" >/dev/null &
  pid=$!
  waitForFile "$dir/ffmpeg.pid" $pid "$what: ffmpeg"
  child=$(cat "$dir/ffmpeg.pid")
  kill -s TERM $pid
  wait $pid
  rc=$?
  [ $rc -ne 0 ] || fail "$what: exit status 0 after SIGTERM"
  grep -q "stopped after an interruption" "$dir/sigterm.err" || fail "$what: no message: $(cat "$dir/sigterm.err")"
  if kill -0 "$child" 2>/dev/null && ! grep -q '^State:.*Z' "/proc/$child/status" 2>/dev/null; then
    kill "$child"
    fail "$what: the ffmpeg program ($child) is still running"
  fi
  echo "SIGTERM: $what exit status $rc, ffmpeg stopped: $(cat "$dir/sigterm.err")"
}
stopped sovs-video "$exe" "$csv"
one_run="--scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 0.5 --no-plots --quiet --video"
stopped sovs-experiments "$study" $one_run --out "$dir/study-stopped"

PATH="$dir/bin-writes-nothing:$PATH" "$study" $one_run --out "$dir/study-no-video" 2>"$dir/no-video.err"
rc=$?
[ $rc -eq 1 ] || fail "an ffmpeg that writes nothing: study exit status $rc, expected 1"
grep -q "wrote no complete video to '$dir/study-no-video/fixed-L1_SO_L1_Lv_noise0_seed1.mp4'" "$dir/no-video.err" ||
  fail "an ffmpeg that writes nothing: $(cat "$dir/no-video.err")"
echo "an ffmpeg that writes nothing: $(cat "$dir/no-video.err")"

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
