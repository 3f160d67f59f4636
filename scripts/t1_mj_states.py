#!/usr/bin/env python3
"""MuJoCo's T1 (rcsssmj 0.2.1 in-process) replaying a golden trace, with full states.

Plays a T1 golden trace's commands (tests/golden/rcssservermj/*.csv, rows aligned to the
physics: row k's command acts in step k) open loop on rcsssmj's own SoccerSimulation, driven
in-process like the server's sequential loop (set actions, step 4 x 5 ms, perceive), and
writes per row the full state at the end of the cycle and at the start of its last 5 ms step
(what the perception shows) as JSON:

    {"trace": NAME, "beam": [x, y, yaw], "joints": [names in effector order],
     "rows": [{"cmd": [[q, dq, kp, kd, tau] x 23] (SI),
               "end": STATE, "sensed": STATE, "trace_z": z, "trace_q_deg": [...]}]}

    STATE = {"pos": [x, y, z] torso origin (world), "quat": [w, x, y, z],
             "linvel": origin velocity (world), "angvel": (world),
             "q": [23 rad], "dq": [23 rad/s], "contacts": [[geom1, geom2, normal force N]]}

The states feed `cargo run --release -p skillopt-sim --example t1_state_step` (skillopt's
T1World started from the same state, `scripts/t1_fidelity.py` compares). Uses the installed
rcsssmj as a library (its model and world, nothing copied).

    python3 scripts/t1_mj_states.py tests/golden/rcssservermj/getup_back.csv out.json
"""
import csv
import json
import math
import sys

import mujoco
import numpy as np

REPO = __file__.rsplit('/scripts/', 1)[0]


class _Params:
    model_name = 'T1'
    team_name = 'A'
    player_no = 1


def make_sim():
    from rcsssmj.games.soccer.sim.soccer_referee import SoccerReferee
    from rcsssmj.games.soccer.sim.soccer_sim import SoccerSimulation
    from rcsssmj.games.soccer.soccer_fields import create_soccer_field
    from rcsssmj.games.soccer.soccer_rules import create_soccer_rule_book

    rules = create_soccer_rule_book('ssim')
    sim = SoccerSimulation(field=create_soccer_field(rules.default_field_version.value), rules=rules,
                           referee=SoccerReferee())
    assert sim.init()
    # rcsssmj 0.2.1 cannot add a player before the first step (the server always steps first).
    sim.step([])
    agent = sim.add_players([_Params()])[0]
    assert agent is not None
    return sim, agent


def load_trace(path):
    meta = {}
    lines = []
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                k, _, v = line[1:].partition(':')
                meta[k.strip()] = v.strip()
            else:
                lines.append(line)
    rows = list(csv.DictReader(lines))
    return meta, rows


def model_joints():
    with open(f'{REPO}/robots/t1/t1.json') as f:
        d = json.load(f)
    return [(j['name'], j['effector'], j['perceptor']) for j in d['joints']]


class MjT1:
    """Handles to one T1 in rcsssmj's MuJoCo model."""

    def __init__(self, sim, agent):
        self.sim, self.agent = sim, agent
        self.pre = agent.agent_id.prefix
        self.m, self.d = sim.mj_model, sim.mj_data
        self.joints = model_joints()
        self.jq = [self.m.joint(self.pre + n).qposadr[0] for n, _, _ in self.joints]
        self.jv = [self.m.joint(self.pre + n).dofadr[0] for n, _, _ in self.joints]
        root = self.m.joint(self.pre + 'root')
        self.rq, self.rv = root.qposadr[0], root.dofadr[0]
        self.torso = self.m.body(self.pre + 'torso').id
        self.act = [(self.m.actuator(self.pre + e + '_pos').id, self.m.actuator(self.pre + e + '_vel').id,
                     self.m.actuator(self.pre + e + '_tau').id) for _, e, _ in self.joints]

    def set_cmd(self, cmds):
        """Per joint (q, dq, kp, kd, tau), SI: what rcsssmj's motor action does to the actuators."""
        m, d = self.m, self.d
        for (ip, iv, it), (q, dq, kp, kd, tau) in zip(self.act, cmds):
            d.ctrl[it] = tau
            d.ctrl[ip] = q
            d.ctrl[iv] = dq
            m.actuator_gainprm[ip, 0] = kp
            m.actuator_biasprm[ip, 1] = -kp
            m.actuator_gainprm[iv, 0] = kd
            m.actuator_biasprm[iv, 2] = -kd

    def state(self, with_contacts=True):
        m, d = self.m, self.d
        qp = d.qpos[self.rq:self.rq + 7]
        qv = d.qvel[self.rv:self.rv + 6]
        quat = [float(x) for x in qp[3:7]]
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, np.array(quat))
        w_world = rot.reshape(3, 3) @ np.array(qv[3:6])
        s = {
            'pos': [float(x) for x in qp[0:3]],
            'quat': quat,
            'linvel': [float(x) for x in qv[0:3]],
            'angvel': [float(x) for x in w_world],
            'q': [float(d.qpos[a]) for a in self.jq],
            'dq': [float(d.qvel[a]) for a in self.jv],
        }
        if with_contacts:
            cs = []
            f6 = np.zeros(6)
            for i in range(d.ncon):
                c = d.contact[i]
                mujoco.mj_contactForce(m, d, i, f6)
                cs.append([m.geom(c.geom1).name.removeprefix(self.pre), m.geom(c.geom2).name.removeprefix(self.pre),
                           round(float(f6[0]), 3), round(float(c.dist), 5)])
            s['contacts'] = cs
        return s

    def set_state(self, s):
        m, d = self.m, self.d
        d.qpos[self.rq:self.rq + 3] = s['pos']
        d.qpos[self.rq + 3:self.rq + 7] = s['quat']
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, np.array(s['quat']))
        d.qvel[self.rv:self.rv + 3] = s['linvel']
        d.qvel[self.rv + 3:self.rv + 6] = rot.reshape(3, 3).T @ np.array(s['angvel'])
        for a, v in zip(self.jq, s['q']):
            d.qpos[a] = v
        for a, v in zip(self.jv, s['dq']):
            d.qvel[a] = v
        mujoco.mj_forward(m, d)

    def cycle(self):
        """One 20 ms cycle: 3 steps, the state the perception shows, the 4th step."""
        mujoco.mj_step(self.m, self.d, 3)
        mujoco.mj_forward(self.m, self.d)
        sensed = self.state(with_contacts=False)
        mujoco.mj_step(self.m, self.d, 1)
        return sensed


def row_cmds(row, effs):
    out = []
    for e in effs:
        out.append([math.radians(float(row[f'cmd_{e}_q_deg'])), math.radians(float(row[f'cmd_{e}_dq_deg_s'])),
                    float(row[f'cmd_{e}_kp']), float(row[f'cmd_{e}_kd']), float(row[f'cmd_{e}_tau_nm'])])
    return out


def main():
    src, out = sys.argv[1], sys.argv[2]
    meta, rows = load_trace(src)
    beam = [float(x) for x in meta['beam'].split()]
    from rcsssmj.games.soccer.sim.soccer_actions import BeamAction

    sim, agent = make_sim()
    t1 = MjT1(sim, agent)
    effs = [e for _, e, _ in t1.joints]
    percs = [p for _, _, p in t1.joints]
    # The beam through rcsssmj's own action (left team: x = -|x|), then the rows' commands
    # written straight into the actuators, stepped like the server.
    agent.set_actions([BeamAction(t1.pre + 'beam', (-abs(beam[0]), beam[1], math.radians(beam[2])))])
    sim.step([])  # applies the beam (and steps once with the zero command: no joint command yet)
    # That step is not the trace's row 0: restore the beamed state, at rest.
    st = t1.state(with_contacts=False)
    st.update(pos=[-abs(beam[0]), beam[1], 0.6735], quat=[math.cos(math.radians(beam[2]) / 2), 0, 0,
                                                         math.sin(math.radians(beam[2]) / 2)],
              linvel=[0, 0, 0], angvel=[0, 0, 0], q=[0.0] * 23, dq=[0.0] * 23)
    t1.set_state(st)
    start = t1.state()
    res = []
    for r in rows:
        cmds = row_cmds(r, effs)
        t1.set_cmd(cmds)
        sensed = t1.cycle()
        res.append({'cmd': cmds, 'phase': r.get('phase', ''), 'sensed': sensed, 'end': t1.state(),
                    'trace_z': float(r['torso_z_m']),
                    'trace_q_deg': [float(r[f'{p}_deg']) for p in percs]})
    with open(out, 'w') as f:
        json.dump({'trace': src, 'beam': beam, 'joints': effs, 'start': start, 'rows': res}, f)
    zs = np.array([x['sensed']['pos'][2] for x in res])
    tz = np.array([x['trace_z'] for x in res])
    qd = np.array([[math.degrees(v) for v in x['sensed']['q']] for x in res])
    tq = np.array([x['trace_q_deg'] for x in res])
    print(f'{src}: {len(res)} rows; in-process MuJoCo vs the trace: torso z RMS {np.sqrt(np.mean((zs - tz) ** 2)):.4f} m, '
          f'max {np.max(np.abs(zs - tz)):.4f}; joints RMS {np.sqrt(np.mean((qd - tq) ** 2)):.3f} deg; '
          f'end z {zs[-1]:.3f} (trace {tz[-1]:.3f})')


if __name__ == '__main__':
    main()
