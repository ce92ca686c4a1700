#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# An output folder whose name holds quotes, semicolons, spaces and a command: the study draws its figures (no shell
# reads the name, gnuplot reads it quoted) and runs nothing. A time series with a value that is not finite in a
# plotted column is refused with the file, the line and the column, when a merge draws its figures.
# Usage: check_quoted_out.sh <sovs-experiments> <work dir>
set -u
exe=$1 dir=$2
fail() {
  echo "FAIL: $*"
  exit 1
}
rm -rf "$dir"
mkdir -p "$dir/it's"
cd "$dir" || fail "no $dir"
out="$dir/it's/x';touch F;' \$(touch G) \"\`touch H\`\""
one_run="--scenario fixed-L1 --controller SO --edot Lv --noise 0 --duration 0.5 --quiet"
"$exe" $one_run --out "$out" || fail "the study failed in '$out'"
for f in F G H "it's/F" "it's/G" "it's/H"; do
  [ ! -e "$f" ] || fail "the folder name was run by a shell: $f exists"
done
for png in fig2-fixed-L1.png fig3-ibvs.png; do
  [ -s "$out/$png" ] || fail "no figure '$out/$png'"
done
grep -qF "set output '$dir/it''s/x'';touch F;'' " "$out/fig2-fixed-L1.gp" || fail "the quote is not doubled for gnuplot"
echo "figures drawn in '$out', nothing run"

# A one-shard study merged with plots: a NaN put in err_t is named.
"$exe" $one_run --no-plots --shard 1/1 --out "$dir/shard" || fail "the shard failed"
csv="$dir/shard/fixed-L1_SO_L1_Lv_noise0_seed1.csv"
err_t=$(head -n 1 "$csv" | tr ',' '\n' | grep -n '^err_t$' | cut -d: -f1)
awk -F, -v OFS=, -v c="$err_t" 'NR == 5 { $c = "nan" } 1' "$csv" >"$csv.nan" && mv "$csv.nan" "$csv"
msg=$("$exe" --merge "$dir/shard" --quiet --out "$dir/merged" 2>&1) && fail "a NaN in err_t was drawn"
echo "$msg" | grep -qF "'$dir/merged/fixed-L1_SO_L1_Lv_noise0_seed1.csv' line 5, column 'err_t': 'nan' is not a finite number" ||
  fail "the message does not name the file, line and column: $msg"
echo "refused: $msg"
