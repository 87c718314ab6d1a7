#!/usr/bin/env python3
"""Wall time of two `skelhex` binaries on the same runs, alternating between them.

The runs are those of one variant in a results.json written by run_models.py (its surface,
skeleton and options). Each run goes A, B, A, B, ... under `nice -n 10`, so that a slower minute
of a shared machine weighs on both alike; the table gives the medians and their ratio A / B.
"""
import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def run_args(cmd: list, out: Path) -> list:
    """The arguments of a results.json command, writing to `out` and without its stats file."""
    args = list(cmd[1:])
    args[args.index("-o") + 1] = str(out)
    if "--stats" in args:
        i = args.index("--stats")
        del args[i:i + 2]
    return args


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a", type=Path, help="first binary")
    ap.add_argument("b", type=Path, help="second binary")
    ap.add_argument("--results", type=Path, default=Path(__file__).parent / "results.json")
    ap.add_argument("--variant", default="default")
    ap.add_argument("--runs", type=int, default=3, help="runs of each binary per model")
    ap.add_argument("--models", default="", help="comma-separated subset")
    args = ap.parse_args()

    rows = [m for m in json.loads(args.results.read_text())["models"]
            if m["variant"] == args.variant and m.get("ok")]
    if args.models:
        wanted = set(args.models.split(","))
        rows = [m for m in rows if m["model"] in wanted]
    if not rows:
        print(f"no {args.variant} rows in {args.results}", file=sys.stderr)
        return 1
    total = {"a": 0.0, "b": 0.0}
    print(f"| model | {args.a} s | {args.b} s | ratio |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory(prefix="skelhex_compare_") as tmp:
        for m in rows:
            run = run_args(m["cmd"], Path(tmp) / "out.mesh")
            times = {"a": [], "b": []}
            for _ in range(args.runs):
                for key, binary in (("a", args.a), ("b", args.b)):
                    start = time.perf_counter()
                    subprocess.run(["nice", "-n", "10", str(binary)] + run, check=True,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    times[key].append(time.perf_counter() - start)
            ma, mb = statistics.median(times["a"]), statistics.median(times["b"])
            total["a"] += ma
            total["b"] += mb
            print(f"| {m['model']} | {ma:.2f} | {mb:.2f} | {ma / mb:.2f} |", flush=True)
    print(f"| total | {total['a']:.2f} | {total['b']:.2f} | {total['a'] / total['b']:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
