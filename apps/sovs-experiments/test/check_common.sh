# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by each check_*.sh of sovs-experiments once it has set exe (the program) and dir (its work folder): unset
# variables are errors, fail() prints FAIL (which ctest's FAIL_REGULAR_EXPRESSION catches) and the reason and exits 1,
# and the work folder starts empty, unless keep_dir is set (a folder of inputs made by another test).
set -u
fail() {
  echo "FAIL: $*"
  exit 1
}
[ -n "${keep_dir:-}" ] || rm -rf "$dir"
# waitForFile FILE PID WHAT: waits up to 60 s for FILE to be written (not empty); past that, kills PID and fails
# saying WHAT was not started.
waitForFile() {
  waited=0
  until [ -s "$1" ]; do
    [ $waited -lt 600 ] || { kill "$2"; fail "$3 was not started within 60 s"; }
    sleep 0.1
    waited=$((waited + 1))
  done
}
