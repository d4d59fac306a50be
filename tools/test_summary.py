#!/usr/bin/env python3
"""Counts test cases in catkin's JUnit result files and prints `tests: N passed, N failed`.

A rostest writes two files: rosunit-*.xml with the test node's own cases, and rostest-*.xml
with one wrapper case per <test> tag. The wrapper counts only when it failed (for example the
launch died before the test node reported), so a passing rostest is not counted twice.
Exit code 1 when any test failed, errored, or no test ran at all."""
import os
import glob
import sys
import xml.etree.ElementTree as ET


def main(result_dir: str) -> int:
    passed = failed = 0
    files = sorted(glob.glob(f"{result_dir}/**/*.xml", recursive=True))
    for path in files:
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as err:
            print(f"unreadable result file {path}: {err}")
            failed += 1
            continue
        wrapper = os.path.basename(path).startswith("rostest-")
        for case in root.iter("testcase"):
            if case.find("skipped") is not None:
                continue
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                print(f"FAILED: {case.get('classname')}.{case.get('name')} ({path})")
            elif not wrapper:
                passed += 1
    print(f"tests: {passed} passed, {failed} failed")
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "catkin_ws/build/test_results"))
