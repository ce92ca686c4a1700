#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# scripts/slurm-study refuses bad arguments, a missing sbatch and an --out that holds a submitted study, each with a
# message naming it and exit status 1, before it submits or creates anything. No Slurm needed.
# Usage: check_slurm_study_refusals.sh <sovs-experiments> <source dir> <work dir>
set -u
exe=$(readlink -f "$1") script="$2/scripts/slurm-study" work=$3
rm -rf "$work"
mkdir -p "$work"
export PATH="$(dirname "$exe"):$PATH"
want_status=1
source "$2"/test/refused.sh
one="--scenario fixed-L1 --controller SO,FO --edot Lv --noise 0" # 2 runs
refused "--out DIR is required" $one
refused "--tasks 0 is out of bounds: integer 1 to 10000" --tasks 0 $one --out "$work/new"
refused "--tasks expects an integer, got 'abc'" --tasks abc $one --out "$work/new"
refused "--tasks expects an integer, got '1e9'" --tasks 1e9 $one --out "$work/new"
refused "--tasks 1000000000 is out of bounds: integer 1 to 10000" --tasks 1000000000 $one --out "$work/new"
refused "--tasks expects an integer, got '-2'" --tasks -2 $one --out "$work/new"
refused "option --tasks needs a value" $one --out "$work/new" --tasks
refused "--cpus-per-task 0 is out of bounds: integer 1 to 1024" --cpus-per-task 0 $one --out "$work/new"
refused "--cpus-per-task expects an integer, got '2.5'" --cpus-per-task 2.5 $one --out "$work/new"
refused "--tasks 3 is more than the 2 runs of the study" --tasks 3 $one --out "$work/new"
refused "--jobs is each task's --cpus-per-task" --jobs 2 $one --out "$work/new"
refused "--shard is what slurm-study does itself" --shard 1/2 $one --out "$work/new"
refused "--scenario: unknown value 'nope'" --scenario nope --out "$work/new"
refused "sovs-experiments refused the study's options" --scenario nope --out "$work/new"
mkdir -p "$work/used/shards"
refused "'$work/used' already holds a submitted study" --tasks 2 $one --out "$work/used"
# A PATH with every program of /usr/bin but sbatch.
mkdir -p "$work/bin"
for f in /usr/bin/*; do
  [ "${f##*/}" = sbatch ] || ln -s "$f" "$work/bin/"
done
PATH="$(dirname "$exe"):$work/bin" refused "sbatch not found on PATH" --tasks 2 $one --out "$work/new"
exit $failed
