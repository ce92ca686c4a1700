#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# scripts/run-fuzz refuses bad arguments, each with a message naming the value and exit status 2, before it installs,
# configures or builds anything; a build folder configured without SOVS_FUZZ is left as it was. No clang needed.
# Usage: check_run_fuzz_refusals.sh <source dir> <work dir>
set -u
script="$1/scripts/run-fuzz" work=$2
rm -rf "$work"
mkdir -p "$work/release"
printf 'CMAKE_CXX_COMPILER:FILEPATH=/usr/bin/c++\nSOVS_FUZZ:BOOL=OFF\n' >"$work/release/CMakeCache.txt"
cp "$work/release/CMakeCache.txt" "$work/cache-before"
want_status=2
source "$1"/test/refused.sh
refused "must be a whole number from 1, got 'abc'" abc "$work/new"
refused "must be a whole number from 1, got '0'" 0 "$work/new"
refused "must be a whole number from 1, got '-5'" -5 "$work/new"
refused "must be a whole number from 1, got '1.5'" 1.5 "$work/new"
refused "must be a whole number from 1, got '007'" 007 "$work/new"
refused "must be a whole number from 1, got ''" "" "$work/new"
refused "the build folder is an empty name" 1 ""
refused "3 arguments, at most 2" 1 "$work/new" extra
refused "'$work/release' holds a build configured without SOVS_FUZZ" 1 "$work/release"
cmp -s "$work/release/CMakeCache.txt" "$work/cache-before" || { echo "FAIL: run-fuzz changed $work/release"; failed=1; }
[ "$(ls "$work/release")" = CMakeCache.txt ] || { echo "FAIL: run-fuzz wrote into $work/release"; failed=1; }
exit $failed
