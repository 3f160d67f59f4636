#!/usr/bin/env python3
"""A T1 dropped lying on its back, MuJoCo (rcsssmj in-process) against skillopt's T1World
(docs/t1.md, "Soft normal contact (session 8)").

    python3 scripts/t1_drop.py LYING_STATES.json [--height 0.3] [--cycles 40] [--out DROP.json]

The start is the last state of LYING_STATES.json (a `scripts/t1_mj_states.py` file of a trace
that ends lying on the back, e.g. fall_back.csv's), raised by HEIGHT m and at rest; the last
row's command (the limp legs of the fall) is held. MuJoCo steps it CYCLES cycles and the
states are written in t1_mj_states.py's format (OUT), then skillopt's world is started in the
same state and stepped with the same commands (`examples/t1_state_step`, T1_* knobs pass
through). Printed per simulator: the torso's vertical velocity just before the landing, the
largest change of its vertical velocity in one cycle, the largest ground force, and the
torso's height at the end.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from t1_mj_states import MjT1, make_sim  # noqa: E402
from t1_fidelity import REPO, ground_force  # noqa: E402


def summary(name, start, states, forces):
    vz = [start['linvel'][2]] + [s['linvel'][2] for s in states]
    dv = [vz[i + 1] - vz[i] for i in range(len(vz) - 1)]
    i = max(range(len(dv)), key=lambda k: abs(dv[k]))
    print(f'{name:>10}: vz before the landing {vz[i]:6.2f} m/s, largest change in a cycle {dv[i]:5.2f} m/s '
          f'(cycle {i}), largest ground force {max(forces):6.0f} N, end z {states[-1]["pos"][2]:.3f} m, '
          f'vz after 1/2/3 cycles of it {vz[i + 1]:5.2f} {vz[min(i + 2, len(vz) - 1)]:5.2f} '
          f'{vz[min(i + 3, len(vz) - 1)]:5.2f}')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('lying')
    ap.add_argument('--height', type=float, default=0.3)
    ap.add_argument('--cycles', type=int, default=40)
    ap.add_argument('--out', default='/tmp/t1_drop.json')
    ap.add_argument('--bin', default=os.path.join(REPO, 'target/release/examples/t1_state_step'))
    a = ap.parse_args()
    doc = json.load(open(a.lying))
    last = doc['rows'][-1]
    sim, agent = make_sim()
    t1 = MjT1(sim, agent)
    st = dict(last['end'])
    st['pos'] = [st['pos'][0], st['pos'][1], st['pos'][2] + a.height]
    st.update(linvel=[0.0, 0.0, 0.0], angvel=[0.0, 0.0, 0.0], dq=[0.0] * 23)
    st.pop('contacts', None)
    t1.set_state(st)
    start = t1.state()
    rows = []
    for _ in range(a.cycles):
        t1.set_cmd(last['cmd'])
        sensed = t1.cycle()
        rows.append({'cmd': last['cmd'], 'phase': 'drop', 'sensed': sensed, 'end': t1.state()})
    with open(a.out, 'w') as f:
        json.dump({'trace': 'drop', 'joints': doc['joints'], 'start': start, 'rows': rows}, f)
    summary('MuJoCo', start, [r['end'] for r in rows], [ground_force(r['end']['contacts'], True) for r in rows])
    out = subprocess.run([a.bin, a.out, str(a.cycles), '0'], capture_output=True, text=True, check=True).stdout
    steps = json.loads(out.splitlines()[0])['steps']
    summary('skillopt', start, [s['end'] for s in steps], [ground_force(s['contacts'], False) for s in steps])


if __name__ == '__main__':
    main()
