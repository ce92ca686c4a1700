#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes what the sovs-video checks read: a one-second run, copies of its time series with a value that is not finite
# (err_t) or a last time that makes billions of frames, a link to /dev/full, and two ffmpeg programs that misbehave:
# one exits with status 0 without writing, one never reads its input (it writes its process id first).
# Usage: make_video_inputs.sh <sovs-experiments> <work dir>
set -eu
exe=$1 dir=$2
rm -rf "$dir"
mkdir -p "$dir"
"$exe" --scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 1 --no-plots --quiet --out "$dir/run"
csv="$dir/run/fixed-L1_SO_L1_Lv_noise0_seed1.csv"
err_t=$(head -n 1 "$csv" | tr ',' '\n' | grep -n '^err_t$' | cut -d: -f1)
awk -F, -v OFS=, -v c="$err_t" 'NR == 4 { $c = "nan" } 1' "$csv" >"$dir/fixed-L1_nan.csv"
head -n 2 "$csv" >"$dir/fixed-L1_far.csv"
sed -n 3p "$csv" | sed 's/^[^,]*,/100000000,/' >>"$dir/fixed-L1_far.csv"
head -n 2 "$csv" >"$dir/fixed-L1_farther.csv"
sed -n 3p "$csv" | sed 's/^[^,]*,/1e300,/' >>"$dir/fixed-L1_farther.csv"
ln -s /dev/full "$dir/full.png"
mkdir -p "$dir/bin-writes-nothing" "$dir/bin-never-reads"
printf '#!/bin/sh\ncat >/dev/null\nexit 0\n' >"$dir/bin-writes-nothing/ffmpeg"
printf '#!/bin/sh\necho $$ >"%s/ffmpeg.pid"\nexec sleep 1000\n' "$dir" >"$dir/bin-never-reads/ffmpeg"
chmod +x "$dir/bin-writes-nothing/ffmpeg" "$dir/bin-never-reads/ffmpeg"
