"""Every code block in README.md and docs/*.md compiles and runs, or is
marked as illustrative.

Fenced blocks by info string:
  c                 compiled (C11, -Wall -Wextra -Werror), linked with libmmg,
                    libmmg-cal and stubs.c (which stands in for the
                    hardware: adc_read/read_sensor feed simulated samples),
                    and run (exit status 0, 120 s timeout)
  c illustrative    a fragment: not compiled
  sh illustrative, text, json, python illustrative, rust illustrative: not code run here
  python, rust      must appear verbatim in bindings/README.md, whose blocks
                    the bindings tests run
Indented (4-space) code blocks are not allowed: use a ```text fence.
Usage: check_code_blocks.py SRCDIR INCLUDEDIR LIBDIR CALLIBDIR CC
"""
import os
import re
import subprocess
import sys
import tempfile

src, incdir, libdir, callibdir, cc = sys.argv[1:6]
files = [os.path.join(src, "README.md")] + sorted(
    os.path.join(src, "docs", f) for f in os.listdir(os.path.join(src, "docs")) if f.endswith(".md"))
bind_readme = os.path.join(src, "bindings", "README.md")
bind_text = open(bind_readme).read() if os.path.exists(bind_readme) else ""
stubs = os.path.join(src, "tests", "docs", "stubs.c")

NOT_RUN = {"c illustrative", "sh illustrative", "text", "json", "python illustrative",
           "rust illustrative", "toml illustrative", "sh"}
fence = re.compile(r"^```(.*)$")
problems, compiled, skipped, verified = [], 0, 0, 0


def blocks(path):
    lines = open(path).read().split("\n")
    i, in_list, prev_blank = 0, False, True
    while i < len(lines):
        m = fence.match(lines[i])
        if m:
            info = m.group(1).strip()
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            yield info, "\n".join(lines[i + 1:j]) + "\n", i + 1
            i, prev_blank = j + 1, False
            continue
        line = lines[i]
        if re.match(r"^\s*([-*]|\d+\.)\s", line):
            in_list = True
        elif line.strip() == "":
            pass
        elif not line.startswith(" "):
            in_list = False
        if line.startswith("    ") and line.strip() and prev_blank and not in_list:
            yield "indented", line, i + 1
        prev_blank = line.strip() == ""
        i += 1


with tempfile.TemporaryDirectory() as tmp:
    for path in files:
        rel = os.path.relpath(path, src)
        for info, code, line in blocks(path):
            where = f"{rel}:{line}"
            if info == "indented":
                problems.append(f"{where}: indented code block (use a ```text fence): {code.strip()[:40]}")
            elif info == "c":
                c_file = os.path.join(tmp, f"block{compiled}.c")
                exe = os.path.join(tmp, f"block{compiled}")
                open(c_file, "w").write(code)
                cmd = [cc, "-std=c11", "-Wall", "-Wextra", "-Werror", "-Wno-unused-parameter",
                       "-I", incdir, c_file, stubs, "-o", exe, "-L", libdir, "-L", callibdir,
                       "-lmmg-cal", "-lmmg", "-lm", f"-Wl,-rpath,{libdir}:{callibdir}"]
                r = subprocess.run(cmd, capture_output=True, text=True)
                if r.returncode != 0:
                    problems.append(f"{where}: does not compile:\n{r.stderr}")
                else:
                    try:
                        r = subprocess.run([exe], capture_output=True, text=True, timeout=120)
                        if r.returncode != 0:
                            problems.append(f"{where}: exits with {r.returncode}:\n{r.stdout}{r.stderr}")
                    except subprocess.TimeoutExpired:
                        problems.append(f"{where}: timed out")
                compiled += 1
            elif info in ("python", "rust"):
                if code.strip() and code.strip() in bind_text:
                    verified += 1
                else:
                    problems.append(f"{where}: {info} block not found verbatim in bindings/README.md")
            elif info in NOT_RUN:
                skipped += 1
            else:
                problems.append(f"{where}: code block without a recognised info string ('{info}')")

print(f"{compiled} C blocks compiled and run, {verified} binding blocks verified, {skipped} marked not run")
for p in problems:
    print("PROBLEM", p)
sys.exit(1 if problems else 0)
