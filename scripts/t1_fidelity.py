#!/usr/bin/env python3
"""skillopt's T1World against MuJoCo's T1 from the same states (issue 11, T1 fidelity).

    python3 scripts/t1_fidelity.py STATES.json [--every N] [--horizon H] [--bin PATH] [--by-joint]

STATES.json comes from `scripts/t1_mj_states.py` (rcsssmj's MuJoCo replaying a golden trace:
the full state after every row). Every N-th row k (default 5) is a start: skillopt's world is
put in MuJoCo's state before row k and stepped H cycles (default 10) with the same commands
(`cargo run --release -p skillopt-sim --example t1_state_step`, built first); each cycle is
compared with MuJoCo's. Printed per trace phase (beam, prepare, settle, skill, wait_after)
after 1 cycle and after H: joint angle and velocity errors (RMS over joints and starts), torso
position, height, orientation and velocities, and the ground's total normal force (MuJoCo's
`mj_contactForce`, rapier's impulses / dt). Environment variables T1_* pass through to the
example (physics knobs, see its source).
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def quat_angle_deg(a, b):
    d = abs(sum(x * y for x, y in zip(a, b))) / (np.linalg.norm(a) * np.linalg.norm(b))
    return math.degrees(2 * math.acos(min(1.0, d)))


def ground_force(contacts, mj):
    if mj:
        return sum(f for g1, g2, f, _ in contacts if 'pitch' in (g1, g2) and 'ball' not in (g1, g2))
    return sum(f for a, b, f in contacts if a == 'ground' or b == 'ground')


def errors(mj, so, mj_contacts, so_contacts):
    q = np.degrees(np.array(so['q']) - np.array(mj['q']))
    dq = np.degrees(np.array(so['dq']) - np.array(mj['dq']))
    return {
        'q_deg': q,
        'dq_deg_s': dq,
        'pos_m': float(np.linalg.norm(np.array(so['pos']) - np.array(mj['pos']))),
        'z_m': float(so['pos'][2] - mj['pos'][2]),
        'rot_deg': quat_angle_deg(so['quat'], mj['quat']),
        'linvel_m_s': float(np.linalg.norm(np.array(so['linvel']) - np.array(mj['linvel']))),
        'angvel_rad_s': float(np.linalg.norm(np.array(so['angvel']) - np.array(mj['angvel']))),
        'fz_mj': ground_force(mj_contacts, True),
        'fz_so': ground_force(so_contacts, False),
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('states')
    ap.add_argument('--every', type=int, default=5)
    ap.add_argument('--horizon', type=int, default=10)
    ap.add_argument('--bin', default=os.path.join(REPO, 'target/release/examples/t1_state_step'))
    ap.add_argument('--by-joint', action='store_true')
    ap.add_argument('--phases', default='')
    ap.add_argument('--json', action='store_true')
    a = ap.parse_args()
    doc = json.load(open(a.states))
    rows = doc['rows']
    joints = doc['joints']
    starts = [k for k in range(0, len(rows) - a.horizon + 1, a.every)]
    if a.phases:
        starts = [k for k in starts if rows[k]['phase'] in a.phases.split(',')]
    out = subprocess.run([a.bin, a.states, str(a.horizon)] + [str(k) for k in starts],
                         capture_output=True, text=True, check=True).stdout
    by_phase = {}
    for line in out.splitlines():
        r = json.loads(line)
        k = r['start']
        ph = rows[k]['phase']
        for i, st in enumerate(r['steps']):
            mj = rows[k + i]
            e = errors(mj['end'], st['end'], mj['end']['contacts'], st['contacts'])
            by_phase.setdefault(ph, {}).setdefault(i, []).append(e)
    summary = {}
    name = os.path.basename(doc['trace'])
    for ph, steps in by_phase.items():
        for i in sorted({0, a.horizon - 1} & set(steps)):
            es = steps[i]
            q = np.array([e['q_deg'] for e in es])
            dq = np.array([e['dq_deg_s'] for e in es])
            s = {
                'starts': len(es),
                'q_rms_deg': float(np.sqrt(np.mean(q ** 2))),
                'dq_rms_deg_s': float(np.sqrt(np.mean(dq ** 2))),
                'pos_mean_m': float(np.mean([e['pos_m'] for e in es])),
                'z_mean_m': float(np.mean([e['z_m'] for e in es])),
                'rot_mean_deg': float(np.mean([e['rot_deg'] for e in es])),
                'linvel_mean_m_s': float(np.mean([e['linvel_m_s'] for e in es])),
                'angvel_mean_rad_s': float(np.mean([e['angvel_rad_s'] for e in es])),
                'fz_mj_mean_n': float(np.mean([e['fz_mj'] for e in es])),
                'fz_so_mean_n': float(np.mean([e['fz_so'] for e in es])),
            }
            if a.by_joint:
                s['q_rms_by_joint'] = dict(zip(joints, np.sqrt(np.mean(q ** 2, axis=0)).round(2).tolist()))
                s['dq_rms_by_joint'] = dict(zip(joints, np.sqrt(np.mean(dq ** 2, axis=0)).round(1).tolist()))
            summary[f'{ph}@{i + 1}'] = s
    if a.json:
        print(json.dumps({'trace': name, 'horizon': a.horizon, 'summary': summary}))
        return
    print(f'{name}: {len(starts)} starts every {a.every} rows, horizon {a.horizon} cycles')
    print(f'{"phase@cycles":>16} {"n":>4} {"q RMS deg":>9} {"dq RMS d/s":>10} {"pos m":>7} {"dz m":>8} '
          f'{"rot deg":>7} {"v m/s":>6} {"w rad/s":>7} {"Fz mj/so N":>14}')
    for key, s in summary.items():
        print(f'{key:>16} {s["starts"]:>4} {s["q_rms_deg"]:9.3f} {s["dq_rms_deg_s"]:10.2f} {s["pos_mean_m"]:7.4f} '
              f'{s["z_mean_m"]:8.4f} {s["rot_mean_deg"]:7.3f} {s["linvel_mean_m_s"]:6.3f} '
              f'{s["angvel_mean_rad_s"]:7.3f} {s["fz_mj_mean_n"]:6.0f}/{s["fz_so_mean_n"]:<6.0f}')
        if a.by_joint:
            print('   q by joint:', s['q_rms_by_joint'])
            print('   dq by joint:', s['dq_rms_by_joint'])


if __name__ == '__main__':
    main()
