"""Count test results over all build directories (meson-logs/*.json: one
file per `meson test` run, e.g. testlog.json and memcheck.json) and
the stages' own result files (build*/stage-results.txt: lines "name ok|fail")."""
import glob
import json
import os
import sys

root = sys.argv[1]
# only the stages' own build directories (a developer's other build*
# directories must not be counted)
STAGE_DIRS = ["build", "build-clang", "build-asan", "build-tsan", "build-fuzz", "build-abi",
              "build-m7", "build-m4f", "build-hosttarget"]
dirs = [os.path.join(root, d) for d in STAGE_DIRS]
passed = failed = 0
for log in [l for d in dirs for l in glob.glob(os.path.join(d, "meson-logs", "*.json"))]:
    seen = {}
    with open(log) as f:
        for line in f:
            try:
                r = json.loads(line)
            except ValueError:
                continue
            seen[r["name"]] = r["result"]  # the last run of a test counts
    for res in seen.values():
        if res in ("OK", "EXPECTEDFAIL", "SKIP"):
            passed += 1
        else:
            failed += 1
for res in [os.path.join(d, "stage-results.txt") for d in dirs if os.path.exists(os.path.join(d, "stage-results.txt"))]:
    with open(res) as f:
        for line in f:
            parts = line.split()
            if len(parts) == 2:
                if parts[1] == "ok":
                    passed += 1
                else:
                    failed += 1
print(passed, failed)
