#!/usr/bin/env python3
"""Every test that reads another test's run requires that test's fixture.

  check_fixtures.py BUILD_DIR

A deal.II scene test scenes/NAME.SUFFIX runs in tests/scenes/NAME.SUFFIX/
(its 2-rank twin scenes/NAME.mpirun=2.SUFFIX in .../NAME.SUFFIX/mpirun=2/).
A test whose command names a path inside such a folder reads that run, so
it must list, in FIXTURES_REQUIRED, a fixture the run's test sets up;
otherwise `ctest -R` on the reader alone fails (or passes on the leftovers
of an earlier invocation).  ctest's own listing (--show-only=json-v1) is
the input, so the check sees the properties exactly as ctest does.
"""
import json
import os
import re
import subprocess
import sys


def main(build):
    listing = json.loads(subprocess.run(
        ["ctest", "--show-only=json-v1"], cwd=build, check=True,
        capture_output=True, text=True).stdout)
    tests = {t["name"]: t for t in listing["tests"]}

    def prop(test, name):
        for p in test.get("properties", []):
            if p["name"] == name:
                return set(p["value"] if isinstance(p["value"], list)
                           else [p["value"]])
        return set()

    scenes = os.path.join(os.path.abspath(build), "tests", "scenes") + os.sep
    run_re = re.compile(re.escape(scenes) +
                        r"([\w.-]+)\.(debug|release)(/mpirun=2)?(/|$)")
    missing, checked = [], 0
    for name, test in tests.items():
        readers = set()
        command = test.get("command", [])
        if any(a.endswith("run_test.cmake") for a in command):
            continue  # deal.II's own scene test: it writes its folder
        for arg in command:
            for m in run_re.finditer(arg):
                suffix = m.group(2)
                writer = (f"scenes/{m.group(1)}.mpirun=2.{suffix}"
                          if m.group(3) else f"scenes/{m.group(1)}.{suffix}")
                if writer != name:
                    readers.add(writer)
        for writer in sorted(readers):
            checked += 1
            if writer not in tests:
                missing.append(f"{name}: reads the run of {writer}, "
                               "which is not a test")
            elif not prop(tests[writer], "FIXTURES_SETUP") & prop(
                    test, "FIXTURES_REQUIRED"):
                missing.append(f"{name}: reads the run of {writer} but "
                               "requires none of its fixtures "
                               f"{sorted(prop(tests[writer], 'FIXTURES_SETUP'))}")
    for line in missing:
        print(line)
    print(f"{checked} reads of other tests' runs checked, "
          f"{len(missing)} without a fixture")
    if checked == 0:
        print("no reads found: the listing or the folder layout changed")
        return 1
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
