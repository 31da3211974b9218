# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs a case in a fresh interpreter, for what could crash or hang it: a
crash then fails that test only, a hang ends in a timeout."""
import os
import subprocess
import sys
import textwrap

# A child's time limit: GRANULARGAS_TEST_TIMEOUT where the suite runs slowly
# (valgrind sets 900 s), else 120 s.
TIMEOUT = float(os.environ.get("GRANULARGAS_TEST_TIMEOUT", "120"))


def run_child(code, timeout=TIMEOUT, prelude=""):
    """stdout of `prelude` + `code` (dedented) run by this interpreter; a
    failing assertion, with stdout and stderr, if it exits non-zero."""
    r = subprocess.run([sys.executable, "-c", prelude + textwrap.dedent(code)], capture_output=True, text=True,
                       timeout=timeout)
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r.stdout
