"""What the end-to-end check scripts of tests/ share: how a missing requirement ends a check, and
how a command is run and shown."""
import os
import subprocess
import sys


def missing(what):
    """Skips the check (exit 77) for want of `what`; fails it (exit 1) when CI is set, so that
    nothing fades quietly there."""
    if os.environ.get("CI"):
        print(f"FAILED: {what} (required when CI is set)")
        sys.exit(1)
    print(f"skipped: {what}")
    sys.exit(77)


def run(command):
    """Runs `command`, shown first, and returns its exit code."""
    print("+ " + " ".join(str(part) for part in command), flush=True)
    return subprocess.run(command).returncode
