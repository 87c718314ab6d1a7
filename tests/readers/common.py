"""What the reader tests share: the folder mesh_cactus.py wrote, its expected counts, skips."""
import importlib
import json
import os
import sys


def require(module):
    """The module, or exit 77 (skip) naming the Debian package; 1 when CI is set."""
    try:
        return importlib.import_module(module)
    except ImportError as e:
        print(f"{module} not importable ({e}): install it with scripts/install-deps.sh")
        sys.exit(1 if os.environ.get("CI") else 77)


def meshes():
    """The folder of CACTUS's files and the counts skelhex's own reader found."""
    folder = sys.argv[1]
    if not os.path.exists(os.path.join(folder, "expected.json")):
        print(f"no CACTUS meshes in {folder}: the shared data is absent (readers.mesh_cactus)")
        sys.exit(1 if os.environ.get("CI") else 77)
    with open(os.path.join(folder, "expected.json")) as f:
        return folder, json.load(f)


def check(condition, message):
    if not condition:
        print("FAILED:", message)
        sys.exit(1)
