#!/usr/bin/env python3
"""Speed of bare MuJoCo (rcsssmj 0.2.1's own compiled model, in-process) on a recorded
RCSSServerMJ trace's commands: the same workload as skillopt's
`cargo run --release -p skillopt-fidelity --example t1_trace_bench` (scripts/t1-bench-compare.sh).

Open loop from the trace's beam (as scripts/t1_mj_states.py sets it up), every row's PD command
written into the actuators (rcsssmj's motor action: gains and targets, precomputed as arrays so
that Python's share is a few vector copies per cycle), 4 x mj_step(5 ms) per row; the whole trace
played LOOPS times from the same start (state restored between loops; only the rows are timed).

    python3 scripts/t1_mj_trace_bench.py [TRACE] [LOOPS] [RUNS] [--cpu C]
"""
import json
import math
import os
import statistics
import sys
import time

import mujoco
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import t1_mj_states as mj  # noqa: E402  (the model set-up and trace reader, not copied)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith('--cpu')]
    if '--cpu' in sys.argv:
        os.sched_setaffinity(0, {int(sys.argv[sys.argv.index('--cpu') + 1])})
        args = [a for a in args if a != sys.argv[sys.argv.index('--cpu') + 1]]
    path = args[0] if len(args) > 0 and args[0] else f'{mj.REPO}/tests/golden/rcssservermj/getup_back.csv'
    loops = int(args[1]) if len(args) > 1 else 10
    runs = int(args[2]) if len(args) > 2 else 3
    meta, rows = mj.load_trace(path)
    beam = [float(x) for x in meta['beam'].split()]
    from rcsssmj.games.soccer.sim.soccer_actions import BeamAction

    sim, agent = mj.make_sim()
    t1 = mj.MjT1(sim, agent)
    m, d = t1.m, t1.d
    effs = [e for _, e, _ in t1.joints]
    # Uninitialised after the join (agent.py raw clears them too). rcsssmj's beam step may still
    # warn about a huge CTRL once: that step's state is replaced just below.
    d.ctrl[:] = 0.0
    agent.set_actions([BeamAction(t1.pre + 'beam', (-abs(beam[0]), beam[1], math.radians(beam[2])))])
    sim.step([])
    st = t1.state(with_contacts=False)
    st.update(pos=[-abs(beam[0]), beam[1], 0.6735],
              quat=[math.cos(math.radians(beam[2]) / 2), 0, 0, math.sin(math.radians(beam[2]) / 2)],
              linvel=[0, 0, 0], angvel=[0, 0, 0], q=[0.0] * 23, dq=[0.0] * 23)
    t1.set_state(st)
    qpos0, qvel0 = d.qpos.copy(), d.qvel.copy()
    ip = np.array([a[0] for a in t1.act])
    iv = np.array([a[1] for a in t1.act])
    it = np.array([a[2] for a in t1.act])
    cmds = np.array([mj.row_cmds(r, effs) for r in rows])  # rows x 23 x (q, dq, kp, kd, tau)
    rates = []
    for _ in range(runs):
        elapsed = 0.0
        z = 0.0
        for _ in range(loops):
            d.qpos[:] = qpos0
            d.qvel[:] = qvel0
            d.act[:] = 0.0
            d.qacc_warmstart[:] = 0.0
            mujoco.mj_forward(m, d)
            t0 = time.perf_counter()
            for c in cmds:
                d.ctrl[it] = c[:, 4]
                d.ctrl[ip] = c[:, 0]
                d.ctrl[iv] = c[:, 1]
                m.actuator_gainprm[ip, 0] = c[:, 2]
                m.actuator_biasprm[ip, 1] = -c[:, 2]
                m.actuator_gainprm[iv, 0] = c[:, 3]
                m.actuator_biasprm[iv, 2] = -c[:, 3]
                mujoco.mj_step(m, d, 4)
            elapsed += time.perf_counter() - t0
            z = float(d.qpos[t1.rq + 2])
        rate = len(cmds) * loops / elapsed
        rates.append(rate)
        print(json.dumps({'trace': os.path.basename(path), 'cycles': len(cmds) * loops, 'wall_s': round(elapsed, 4),
                          'cycles_per_s': round(rate, 1), 'end_torso_z_m': round(z, 4)}), flush=True)
    print(json.dumps({'mujoco': mujoco.__version__, 'trace': os.path.basename(path), 'runs': runs,
                      'median_cycles_per_s': round(statistics.median(rates), 1)}))


if __name__ == '__main__':
    main()
