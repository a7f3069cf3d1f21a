#!/usr/bin/env python3
"""Whole-process times of asym's commands, side by side with the python-flint peer.

What a user waits for is the whole process, so each command is run as one (release build),
`--runs` times (default 3); the table gives the median wall time and the largest peak
resident memory. The peer (scripts/flint_thin_layer.py, the same recursion on fmpq_poly) is
checked to agree exactly with asym through K = 41 before anything is timed.

    python3 scripts/whole_process.py [--runs N] [--quick] [--out FILE.md]

`--quick` leaves out the commands that take minutes. python-flint is installed from PyPI
if it is missing. The commands that spread work over the cores are also timed on one core
(`taskset -c 0`), and the table gives the speedup.
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
from fractions import Fraction

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ASYM = os.path.join(ROOT, "target", "release", "asym")
PEER = [sys.executable, os.path.join(ROOT, "scripts", "flint_thin_layer.py")]

# (what the user runs, arguments, quick?, also on one core?)
COMMANDS = [
    ("derive thin-layer --orders 81 --format json", [ASYM, "derive", "thin-layer", "--orders", "81", "--format", "json"], False, True),
    ("derive thin-layer --orders 81 --format text", [ASYM, "derive", "thin-layer", "--orders", "81"], False, False),
    ("derive thin-layer --orders 150", [ASYM, "derive", "thin-layer", "--orders", "150"], False, False),
    ("derive thin-layer --orders 81 --lift-only", [ASYM, "derive", "thin-layer", "--orders", "81", "--lift-only"], True, True),
    ("derive thin-layer --orders 81 --lift-only --free-rotation", [ASYM, "derive", "thin-layer", "--orders", "81", "--lift-only", "--free-rotation"], True, False),
    ("derive thin-layer --orders 150 --lift-only", [ASYM, "derive", "thin-layer", "--orders", "150", "--lift-only"], False, True),
    ("resum thin-layer --orders 41", [ASYM, "resum", "thin-layer", "--orders", "41"], True, False),
    ("resum thin-layer --orders 81", [ASYM, "resum", "thin-layer", "--orders", "81"], False, True),
    ("resum thin-layer --orders 150", [ASYM, "resum", "thin-layer", "--orders", "150"], False, False),
    ("derive journal --eps-x 0.5", [ASYM, "derive", "journal", "--eps-x", "0.5"], True, False),
    ("derive soft-slider --maximum", [ASYM, "derive", "soft-slider", "--maximum"], True, False),
    ("derive degenerate --n 50", [ASYM, "derive", "degenerate", "--n", "50"], True, False),
    ("solve thin-layer --eta 2", [ASYM, "solve", "thin-layer", "--eta", "2"], True, False),
    ("peer: python-flint, K = 81, every p_k", PEER + ["81", "--pressure"], False, False),
    ("peer: python-flint, K = 41, every p_k", PEER + ["41", "--pressure"], True, False),
]


GNU_TIME = "/usr/bin/time"


def run_once(argv):
    """Wall time (s) and peak resident memory (MiB, through GNU time: a child forked from
    this script would count this script's memory as its own; `None` without GNU time)."""
    report = os.path.join(ROOT, "target", "whole_process.rss")
    wrapped = [GNU_TIME, "-f", "%M", "-o", report] + argv if os.path.exists(GNU_TIME) else argv
    start = time.perf_counter()
    subprocess.run(wrapped, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    wall = time.perf_counter() - start
    rss = None
    if wrapped is not argv:
        with open(report) as f:
            rss = int(f.read().split()[-1]) / 1024.0
    return wall, rss


def ensure_flint():
    try:
        import flint  # noqa: F401
    except ImportError:
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "python-flint"], check=True)


def check_peer(k=41):
    """The peer and asym agree on every L_k, C_k, Gamma_k through K, exactly."""
    peer = json.loads(subprocess.run(PEER + [str(k)], capture_output=True, text=True, check=True).stdout)
    ours = json.loads(subprocess.run([ASYM, "derive", "thin-layer", "--orders", str(k), "--lift-only", "--format", "json"],
                                     capture_output=True, text=True, check=True).stdout)

    def rational(s):
        return Fraction(s.replace("*pi", "").replace("pi", "1"))

    for key, peer_key in [("lift", "lift_over_pi"), ("flux_constant", "flux_constant"), ("torque", "torque_over_pi")]:
        if [rational(e["exact"]) for e in ours["series"][key]["entries"]] != [Fraction(v) for v in peer[peer_key]]:
            raise SystemExit(f"the peer and asym disagree on {key}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out")
    a = ap.parse_args()
    subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    ensure_flint()
    check_peer()
    rows = []
    taskset = shutil.which("taskset")
    for name, argv, quick, one_core in COMMANDS:
        if a.quick and not quick:
            continue
        samples = [run_once(argv) for _ in range(a.runs)]
        wall = statistics.median(s[0] for s in samples)
        rss = [s[1] for s in samples if s[1] is not None]
        memory = f"{max(rss):.0f} MiB" if rss else "n/a"
        single, speedup = "", ""
        if one_core and taskset and (os.cpu_count() or 1) > 1:
            alone = statistics.median(run_once([taskset, "-c", "0"] + argv)[0] for _ in range(a.runs))
            single, speedup = f"{alone:.3f} s", f"{alone / wall:.2f}×"
        rows.append(f"| `{name}` | {wall:.3f} s | {memory} | {single} | {speedup} |")
        print(rows[-1], file=sys.stderr)
    import flint
    head = [
        f"Whole processes, median of {a.runs} (`python3 scripts/whole_process.py`), "
        f"{datetime.date.today()}, {platform.machine()}, {os.cpu_count()} cores, python-flint {flint.__version__}:",
        "",
        "| what the user runs | wall time | peak memory | one core | speedup |",
        "|---|---|---|---|---|",
    ]
    table = "\n".join(head + rows) + "\n"
    if a.out:
        tmp = a.out + ".tmp"
        with open(tmp, "w") as f:
            f.write(table)
        os.replace(tmp, a.out)
    print(table)


if __name__ == "__main__":
    main()
