#!/usr/bin/env python3
"""output.plot_times: a plotfile at each listed time, exactly (the steps before it
shortened to land on it), besides the initial and final ones.

Usage: check_plot_times.py CESF DECK WORK T1,T2,...
"""
import glob
import subprocess
import sys

import h5py

cesf, deck, work, times = sys.argv[1:5]
want = [float(t) for t in times.split(",")]
subprocess.run([cesf, "run", deck, "--out", work, "-q", "--set", f"output.plot_times=[{times}]"], check=True)
got = sorted(float(h5py.File(f, "r").attrs["time"]) for f in glob.glob(f"{work}/plt*.h5"))
print("plotfile times:", got)
ok = True
for t in want:
    # Landing on t: the loop sets the time to t itself (no accumulated round-off).
    if not any(g == t for g in got):
        print(f"no plotfile at t = {t}")
        ok = False
if len(got) != len(want) + 2:
    print(f"expected {len(want) + 2} plotfiles (initial, listed, final), found {len(got)}")
    ok = False
sys.exit(0 if ok else 1)
