#!/usr/bin/env python3
"""One cycle from MuJoCo's states at chosen rows: the ground's normal force and the torso's
vertical velocity after the cycle, MuJoCo against skillopt (docs/t1.md, "Soft normal contact").

    python3 scripts/t1_impacts.py STATES.json ROW... [--bin PATH]

STATES.json from `scripts/t1_mj_states.py`; skillopt's world is put in MuJoCo's state before
each row and stepped one cycle by `examples/t1_state_step` (T1_* environment knobs pass
through, e.g. T1_SOFT=1). Fz: MuJoCo's `mj_contactForce` summed over the floor's contacts at
the end of the cycle, rapier's impulses / dt of the cycle's last step.
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from t1_fidelity import REPO, ground_force  # noqa: E402


def main():
    args = sys.argv[1:]
    binary = os.path.join(REPO, 'target/release/examples/t1_state_step')
    if '--bin' in args:
        i = args.index('--bin')
        binary = args[i + 1]
        del args[i:i + 2]
    states, rows_wanted = args[0], [int(x) for x in args[1:]]
    doc = json.load(open(states))
    rows = doc['rows']
    out = subprocess.run([binary, states, '1'] + [str(k) for k in rows_wanted],
                         capture_output=True, text=True, check=True).stdout
    print(f'{"row":>4} {"Fz mj":>8} {"Fz so":>8} {"vz mj":>7} {"vz so":>7} {"z mj":>7} {"z so":>7}')
    for line in out.splitlines():
        r = json.loads(line)
        k = r['start']
        st = r['steps'][0]
        mj = rows[k]['end']
        print(f'{k:>4} {ground_force(mj["contacts"], True):8.0f} '
              f'{ground_force(st["contacts"], False):8.0f} {mj["linvel"][2]:7.2f} '
              f'{st["end"]["linvel"][2]:7.2f} {mj["pos"][2]:7.3f} {st["end"]["pos"][2]:7.3f}')


if __name__ == '__main__':
    main()
