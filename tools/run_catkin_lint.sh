#!/usr/bin/env bash
# Runs catkin_lint on the package and records the outcome as one JUnit test case, so that the
# test summary counts it like any other test. Exit code is catkin_lint's.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/catkin_ws/build/test_results/tillage_sim/catkin_lint.xml}
mkdir -p "$(dirname "$out")"
# The workspace (catkin_ws/build, catkin_ws/devel) sits inside the package root, so catkin_lint
# would flag every built binary there as "executable but not installed"; our own executables are
# installed by install(TARGETS ...), which catkin_lint checks separately.
log=$(PATH=/usr/bin:$PATH catkin_lint -W1 --ignore uninstalled_script --pkg tillage_sim \
  --package-path "$root" 2>&1)
rc=$?
echo "$log"
esc=$(printf '%s' "$log" | sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g')
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<testsuite name="catkin_lint" tests="1">'
  if [ $rc -eq 0 ]; then
    echo '  <testcase classname="catkin_lint" name="package_tillage_sim"/>'
  else
    echo '  <testcase classname="catkin_lint" name="package_tillage_sim">'
    echo "    <failure message=\"catkin_lint reported errors\">$esc</failure>"
    echo '  </testcase>'
  fi
  echo '</testsuite>'
} >"$out"
exit $rc
