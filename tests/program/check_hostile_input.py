#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Input that is hostile rather than wrong, each refused in bounded time with
a message and an exit status (never a crash, a hang, or a run of something
else): TOML nested 50,000 levels deep (toml++ overflowed its stack), devices,
pipes and folders where a file is read (a pipe blocked for ever, /dev/zero
was read into memory, a folder ran the default scene), a --set value that
sets other keys, initial.file rows with trailing junk or duplicated columns, a sweep of 10^6
points that does not fit in memory (it said "std::bad_alloc" alone).
Usage: check_hostile_input.py GRANULARGAS [SANITIZED] (SANITIZED = ON in
sanitizer builds, whose shadow memory an address-space limit does not fit)"""
import os
import subprocess
import sys
import tempfile

program = sys.argv[1]
sanitized = len(sys.argv) > 2 and sys.argv[2].upper() in ("ON", "1", "TRUE")
work = tempfile.mkdtemp()
failures = []


def check(label, args, status, pieces, timeout=60, **kw):
    try:
        p = subprocess.run([program] + args, cwd=work, capture_output=True, text=True, timeout=timeout, **kw)
    except subprocess.TimeoutExpired:
        failures.append(f"{label}: no answer within {timeout} s")
        return
    msg = p.stderr.strip()
    if p.returncode != status or not all(piece in msg for piece in pieces):
        failures.append(f"{label}: status {p.returncode} (expected {status})\n  message: {msg[-400:]}\n"
                        f"  expected: {pieces}")


def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


DEEP = "nested deeper than 64 levels"
# Runs that fail share one folder, which --force lets each take over.
QUICK = ["--set", "run.replicas=1", "--set", "run.burn_in=0.0", "--set", "run.duration=0.1", "-q", "--no-figures",
         "--force"]

# 1. Deep TOML: refused before toml++ parses it (before: SIGSEGV).
write("dotted.toml", "a" + ".a" * 50000 + " = 1\n")
write("header.toml", "[" + ".".join(["a"] * 100000) + "]\n")
write("arrays.toml", "a = " + "[" * 300 + "]" * 300 + "\n")
write("inline.toml", "a = " + "{b = " * 100 + "1" + "}" * 100 + "\n")
write("quoted.toml", "[system]\n" + '"a".' * 70 + "b = 1\n")
for name in ("dotted", "header", "arrays", "inline", "quoted"):
    check(f"deep TOML ({name})", ["run", f"{name}.toml", "--check"], 2, [f"{name}.toml:", DEEP])
check("deep --set", ["run", "--set", "a" + ".a" * 50000 + "=1", "--check"], 2, ["--set:1:", DEEP])
write("deep_sweep.toml", "[grid]\n" + "a." * 50000 + "b = [1]\n")
check("deep sweep file", ["sweep", "deep_sweep.toml"], 2, ["deep_sweep.toml:2:", DEEP])
write("sweep_of_deep.toml", '[sweep]\nscene = "dotted.toml"\n')
check("deep sweep.scene", ["sweep", "sweep_of_deep.toml"], 2, ["dotted.toml:1:", DEEP])
# Not deep: strings holding brackets and dots, numbers, dates, and a scene at
# the bound's scale still read (a mere unknown key here, as any).
write("shallow.toml", 'name = "a.b.c[[[{{{"\n# [[[[ a.b.c.d\nx = [1.5, 2.5, """a\n[b.c.d]"""]\n'
      "when = 1979-05-27 07:32:00\n" + "y = " + "[" * 50 + "]" * 50 + "\n")
check("shallow TOML", ["run", "shallow.toml", "--check"], 2, ["shallow.toml:5:1: when: unknown key"])
# Non-ASCII outside strings and comments (on which toml++ 3.3 reaches
# __builtin_unreachable()); inside them it is text like any other.
with open(os.path.join(work, "utf8.toml"), "wb") as f:
    f.write("\ufeff# Schöne Grüße\nname = \"Größe\"\n[run]\nrun\u021durn_in = 1.0\n".encode())
check("non-ASCII in a key", ["run", "utf8.toml", "--check"], 2,
      ["utf8.toml:4:4: a character outside ASCII outside a string or comment"])
# The same test of toml++ 3.3 skips a line-ending backslash's blanks
# (marzer/tomlplusplus#190; fuzz_scene found '"""\' then U+FE7F): a
# non-ASCII character after a backslash in a basic string is refused, with
# or without blanks and line ends between; elsewhere in strings it reads.
for what, text in (("right after", '"""\\\ufe7fa'), ("after a line end", 'name = """a\\\n  \u00e9"""\n'),
                   ("in a one-line string", 'name = "a\\ \u00a7"\n')):
    with open(os.path.join(work, "backslash.toml"), "wb") as f:
        f.write(text.encode())
    check(f"non-ASCII {what} a backslash", ["run", "backslash.toml", "--check"], 2,
          ["backslash.toml:1:", "after a backslash in a basic string", "refused before parsing"])
with open(os.path.join(work, "backslash.toml"), "wb") as f:
    f.write('name = """a\\\n  b \u00e9"""\n[run]\nburn_in = 1.0\n'.encode())
check("non-ASCII later in a continued string", ["run", "backslash.toml", "--check"], 0, [])

# 2. What is not a regular file, wherever the program reads one.
fifo = os.path.join(work, "pipe.toml")
os.mkfifo(fifo)
os.mkdir(os.path.join(work, "folder.toml"))
for what, path in (("/dev/zero", "/dev/zero"), ("a folder", "folder.toml"), ("a pipe", "pipe.toml")):
    check(f"scene is {what}", ["run", path, "--check"], 2, ["is not a regular file"], timeout=20)
    check(f"sweep file is {what}", ["sweep", path], 2, ["is not a regular file"], timeout=20)
    write("via.toml", f'[sweep]\nscene = "{path}"\n')
    check(f"sweep.scene is {what}", ["sweep", "via.toml"], 2, ["via.toml:2:9: sweep.scene:", "is not a regular file"],
          timeout=20)
    state = f'--set=initial.file="{path}"'
    check(f"initial.file is {what}", ["run", "--set", 'initial.positions="file"', state, "-o", "out", *QUICK], 1,
          ["is not a regular file (initial.file)"], timeout=20)
with open(os.path.join(work, "huge.csv"), "wb") as f:
    f.write(b"x,y\n")
    f.truncate(2 << 30)  # sparse: 2 GB of NUL bytes
check("initial.file of 2 GB", ["run", "--set", 'initial.positions="file"', '--set=initial.file="huge.csv"', "-o", "out",
                               *QUICK], 1, ["huge.csv is larger than", "(initial.file)"], timeout=20)

# 3. A --set is one key and one value: a line break would set other keys.
check("--set with a line break", ["run", "--set", "system.restitution=0.5\n[drive]\nperiod=1.0", "--check"], 2,
      ["holds a line break", "one KEY=VALUE on one line"])
check("--set with a carriage return", ["run", "--set", "seed=3\rname=\"x\"", "--check"], 2, ["holds a line break"])

# 4. initial.file, read strictly.
rows = "".join(f"{0.03 * (i % 32) + 0.01},{0.03 * (i // 32) + 0.01}\n" for i in range(1024))
for label, text, pieces in (
        ("trailing junk", "x,y\n0.05junk,0.01\n" + rows.split("\n", 1)[1], ['row 1, column "x": "0.05junk" is not a finite number']),
        ("duplicated column", "x,y,x\n" + rows.replace("\n", ",0.5\n"), ['column "x" appears twice']),
        ("a cell too many", "x,y\n0.01,0.01,0.3\n" + rows.split("\n", 1)[1], ["row 1 has 3 cells, the header 2"]),
        ("rows beyond N", "x,y\n" + rows + "0.5,0.5\n", ["more than system.n_particles = 1024 rows"]),
        ("an empty cell", "x,y\n,0.01\n" + rows.split("\n", 1)[1], ['row 1, column "x": "" is not a finite number'])):
    write("state.csv", text)
    check(f"initial.file: {label}", ["run", "--set", 'initial.positions="file"', '--set=initial.file="state.csv"', "-o",
                                     "out", *QUICK], 1, ["state.csv", *pieces])
write("state.csv", "x [length], y [length]\n" + rows)
check("initial.file: good, with units", ["run", "--set", 'initial.positions="file"', '--set=initial.file="state.csv"',
                                         "-o", "good", *QUICK], 0, [])

# 5. A sweep too large for the memory it may use says what ran out and why.
if not sanitized:
    import resource

    values = ", ".join(f"{0.1 + 0.0008 * i:.4f}" for i in range(1000))
    amps = ", ".join(f"{0.001 + 1e-6 * i:.6f}" for i in range(1000))
    write("huge_sweep.toml", f"[sweep]\nname = \"huge\"\n[grid]\nsystem.restitution = [{values}]\n"
                             f"drive.amplitude = [{amps}]\n")
    limit = 400 << 20
    check("a sweep of 10^6 points in 400 MB", ["sweep", "huge_sweep.toml", "-q", "--no-figures"], 1,
          ["out of memory expanding huge_sweep.toml into 1000000 runs", "split the sweep"], timeout=120,
          preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_AS, (limit, limit)))

for f in failures:
    print("FAIL " + f)
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
