#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# An output folder whose name holds quotes, semicolons, spaces and a command: the study draws its figures (no shell
# reads the name, gnuplot reads it quoted) and runs nothing. (A value that is not finite in a plotted column:
# testFigures.)
# Usage: check_quoted_out.sh <sovs-experiments> <work dir>
exe=$1 dir=$2
. "$(dirname "$0")/check_common.sh"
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
