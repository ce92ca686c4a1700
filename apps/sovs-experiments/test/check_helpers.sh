# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the check scripts: fail() prints FAIL (which ctest's FAIL_REGULAR_EXPRESSION catches) and exits with 1;
# wait_for_file() waits for a fake program to write its process id.

fail() {
  echo "FAIL: $*"
  exit 1
}

# wait_for_file FILE PID WHAT: waits up to 60 s for FILE to be non-empty; otherwise kills PID and fails naming WHAT.
wait_for_file() {
  waited=0
  until [ -s "$1" ]; do
    [ $waited -lt 600 ] || {
      kill "$2"
      fail "$3 was not started within 60 s"
    }
    sleep 0.1
    waited=$((waited + 1))
  done
}
