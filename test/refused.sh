# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the refusal tests of the shell programs of scripts/ once they have set script (the program's path),
# want_status (the exit status of a refusal) and work (their scratch folder): refused TEXT ARGS... runs the program
# with ARGS and records a failure unless it exits with want_status, its output (standard output and error together)
# contains TEXT, and it did not create $work/new. The test ends with `exit $failed`.
failed=0
refused() {
  local expected=$1 out status name
  shift
  name=${script##*/}
  out=$("$script" "$@" 2>&1)
  status=$?
  if [ $status -ne "$want_status" ]; then
    echo "FAIL: $name $*: exit status $status, expected $want_status ($out)"
    failed=1
  elif ! printf '%s\n' "$out" | grep -qF -- "$expected"; then
    echo "FAIL: $name $*: expected '$expected', got '$out'"
    failed=1
  elif [ -e "$work/new" ]; then
    echo "FAIL: $name $*: created $work/new"
    failed=1
  else
    echo "refused: $name $*: $expected"
  fi
}
