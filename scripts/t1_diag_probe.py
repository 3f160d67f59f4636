#!/usr/bin/env python3
"""MuJoCo's contact regularisation on the T1, in-process: what `T1Physics::contact_diag_approx`
(vendored rapier patch 30) reproduces.

Replays a T1 trace's commands on rcsssmj 0.2.1's own SoccerSimulation (as
`scripts/t1_mj_states.py` does) and, after the cycle of each chosen row, lists every contact's
pyramid rows as MuJoCo 3.5 builds them (`mj_diagApprox`, `mj_makeImpedance`): the separation,
the impedance d, MuJoCo's `efc_R` against the law skillopt implements, R = 2 mu^2 (1 - d) / d
(1 + mu^2) tran with tran = body_invweight0[b1] + body_invweight0[b2] (mu = friction[0],
impratio 1), and the edges' exact A = J M^-1 J' (what skillopt's default takes for tran in place
of body_invweight0: (1 + mu^2) A_n). Then the torso's height at the end.

    python3 scripts/t1_diag_probe.py tests/golden/rcssservermj/stand.csv 100 499
"""
import math
import sys

import mujoco
import numpy as np

import t1_mj_states as S


def main():
    src = sys.argv[1]
    show = {int(x) for x in sys.argv[2:]}
    meta, rows = S.load_trace(src)
    beam = [float(x) for x in meta['beam'].split()]
    from rcsssmj.games.soccer.sim.soccer_actions import BeamAction

    sim, agent = S.make_sim()
    t1 = S.MjT1(sim, agent)
    m, d = t1.m, t1.d
    effs = [e for _, e, _ in t1.joints]
    agent.set_actions([BeamAction(t1.pre + 'beam', (-abs(beam[0]), beam[1], math.radians(beam[2])))])
    sim.step([])
    st = t1.state(with_contacts=False)
    st.update(pos=[-abs(beam[0]), beam[1], 0.6735], quat=[math.cos(math.radians(beam[2]) / 2), 0, 0,
                                                         math.sin(math.radians(beam[2]) / 2)],
              linvel=[0, 0, 0], angvel=[0, 0, 0], q=[0.0] * 23, dq=[0.0] * 23)
    t1.set_state(st)
    worst = 0.0
    for k, r in enumerate(rows):
        t1.set_cmd(S.row_cmds(r, effs))
        t1.cycle()
        if k not in show:
            continue
        mujoco.mj_forward(m, d)
        print(f'row {k}: torso z {d.qpos[t1.rq + 2]:.5f} m, {d.ncon} contacts, cone {m.opt.cone}, '
              f'impratio {m.opt.impratio}')
        J = d.efc_J.reshape(d.nefc, m.nv) if not mujoco.mj_isSparse(m) else None
        for i in range(d.ncon):
            c = d.contact[i]
            a = c.efc_address
            if a < 0:
                continue
            b1, b2 = m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]
            tran = m.body_invweight0[b1, 0] + m.body_invweight0[b2, 0]
            mu = c.friction[0]
            imp = d.efc_KBIP[a, 2]
            law = 2 * mu * mu * (1 - imp) / imp * (1 + mu * mu) * tran
            worst = max(worst, abs(d.efc_R[a] - law) / law)
            exact = ''
            if J is not None:
                A = []
                for e in range(4):
                    x = np.zeros(m.nv)
                    mujoco.mj_solveM(m, d, x.reshape(1, -1), J[a + e].reshape(1, -1))
                    A.append(float(J[a + e] @ x))
                exact = ' exact edge A ' + ' '.join(f'{v:.3f}' for v in A)
            print(f'  {m.geom(c.geom1).name.removeprefix(t1.pre):>12} {m.geom(c.geom2).name.removeprefix(t1.pre):<12}'
                  f' dist {c.dist * 1000:+7.3f} mm  d {imp:.4f}  R {d.efc_R[a]:.4f} (law {law:.4f})'
                  f'  tran {tran:.4f}  diagApprox {d.efc_diagApprox[a]:.4f}{exact}')
    print(f'end: torso z {d.qpos[t1.rq + 2]:.5f} m; worst |R - law| / law {worst:.2e}')


if __name__ == '__main__':
    main()
