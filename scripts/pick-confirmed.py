#!/usr/bin/env python3
"""Re-validates a walk-engine run's confirmed candidates on fresh seeds (issue 14, session 17).

Robust scoring confirms every would-be new best on fresh experiments, but over hundreds of
confirmations a candidate that falls in 1 trial of 10 still passes 32 by luck (the winner's
curse: docs/experiments.md, "The walk engine (session 17)"). This takes the K best-scoring
confirmed candidates of RUN_DIR/journal.jsonl, plays each on N seeds from SEED_BASE with
`skillopt validate` and prints their mean cost under the run's objective (walk_speed, the
weights from RUN_DIR/results.json), so the pick is made on seeds no candidate was chosen on.
The candidates are written as RUN_DIR/picked/<iteration>-<candidate>.xml.

A stopgap for the walk engine only (it writes the parameters by name; the wire of any other
type would need skillopt's decoder): a `skillopt` subcommand is the next step.

Usage: scripts/pick-confirmed.py RUN_DIR [K=12] [SEED_BASE=3298534883328 (3 x 2^40)] [N=200]
"""
import json
import os
import statistics as st
import subprocess
import sys

NAMES = ["period_s", "stride_m", "step_height_m", "hip_height_ratio", "lean_deg", "foot_x_m",
         "foot_y_m", "sway_m", "sway_phase_rad", "double_support_ratio", "arm_swing_deg",
         "gyro_pitch_gain", "gyro_roll_gain", "swing_linear_ratio"]


def main():
    run = sys.argv[1]
    k = int(sys.argv[2]) if len(sys.argv) > 2 else 12
    base = sys.argv[3] if len(sys.argv) > 3 else "3298534883328"
    n = sys.argv[4] if len(sys.argv) > 4 else "200"
    binary = os.environ.get("SKILLOPT", "target/release/skillopt")
    cfg = json.load(open(os.path.join(run, "results.json")))["config"]
    w = cfg["objective"]
    if w.get("objective") != "walk_speed":
        sys.exit(f"{run}: objective {w.get('objective')}; this script scores walk_speed only")
    cands = []
    for line in open(os.path.join(run, "journal.jsonl")):
        it = json.loads(line)
        for c, cand in enumerate(it["candidates"]):
            if cand.get("confirm"):
                cands.append((cand["score"], it["iteration"], c, cand["wire"]))
    cands.sort()
    os.makedirs(os.path.join(run, "picked"), exist_ok=True)
    seen = set()
    print(f"{'candidate':>10} {'run score':>10} {'fresh cost':>10} {'up':>8} {'m/s':>6}")
    for score, it, c, wire in cands:
        if wire in seen:
            continue
        seen.add(wire)
        vals = wire.split()
        if len(vals) > len(NAMES):
            sys.exit(f"{run}: a wire of {len(vals)} values; a walk engine has {len(NAMES)}")
        path = os.path.join(run, "picked", f"{it}-{c}.xml")
        with open(path, "w") as f:
            f.write('<behavior name="WalkEngine" type="WalkEngineBehavior">\n')
            for name, v in zip(NAMES, vals):
                f.write(f'  <param name="{name}" value="{v}" />\n')
            f.write("</behavior>\n")
        out = subprocess.run([binary, "validate", path, "--scenario", cfg["scenario"], "--seeds", n,
                              "--seed-base", base, "--json"], capture_output=True, text=True, check=True)
        rows = [l.split() for l in json.loads(out.stdout)["data"]]
        # The data line: time fall xdist ydist direction ...; walk_speed's utility per experiment.
        cost = -st.mean(1000 + float(r[2]) / float(r[0]) * w["w_v"] - abs(float(r[3])) * w["w_y"]
                        - float(r[1]) * w["w_s"] - abs(float(r[4])) * w["w_h"] for r in rows)
        up = [r for r in rows if r[1] == "0"]
        speed = st.mean(float(r[2]) / float(r[0]) for r in up) if up else 0.0
        print(f"{it:>7}-{c:<2} {score:>10.2f} {cost:>10.2f} {len(up):>4}/{n:<3} {speed:>6.3f}", flush=True)
        if len(seen) >= k:
            break


if __name__ == "__main__":
    main()
