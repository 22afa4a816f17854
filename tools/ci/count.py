"""Count test results over all build directories (meson-logs/*.json: one
file per `meson test` run, e.g. testlog.json and memcheck.json) and
the stages' own result files (build*/stage-results.txt: lines "name ok|fail")."""
import glob
import json
import os
import sys

root = sys.argv[1]
passed = failed = 0
for log in glob.glob(os.path.join(root, "build*", "meson-logs", "*.json")):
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
for res in glob.glob(os.path.join(root, "build*", "stage-results.txt")):
    with open(res) as f:
        for line in f:
            parts = line.split()
            if len(parts) == 2:
                if parts[1] == "ok":
                    passed += 1
                else:
                    failed += 1
print(passed, failed)
