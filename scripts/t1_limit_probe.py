#!/usr/bin/env python3
"""MuJoCo's soft joint limit on the T1, in-process: the numbers `crates/sim/tests/t1.rs`
(`driven_past_its_stop_the_ankle_gives_mujocos_soft_limit_and_comes_back_at_its_rate`) holds
skillopt's `T1Physics::soft_limits` to.

rcsssmj 0.2.1's robot.xml compiled by MuJoCo 3.5.0 with the server's options (timestep 5 ms,
Euler, Newton, 100 iterations, tolerance 1e-8, pyramidal cone; rcsssmj sets them on its world),
no floor: the robot starts at rest at the zero pose 20 m up and falls freely (in free fall
gravity makes no internal forces, so the joints see only the torques given). Every actuator is
off (gains zeroed); the left ankle pitch (`Left_Ankle_Pitch`, range -0.87 .. 0.35 rad, force
limit 20 N m) gets a constant -20 N m (`qfrc_applied`, what the PD command `(0, 0, 0, 0, -20)`
gives) for 0.6 s: it runs into its low stop and settles past it; then the torque is released and
the limit pushes it back. Printed: the ankle's angle past the stop (rad) at the end of each
20 ms cycle, and the steady state's closed form `dist = -R f / (k d)` (at rest `f = D a_ref`):

    python3 scripts/t1_limit_probe.py
"""
import os

import mujoco
import numpy as np


def main() -> None:
    import rcsssmj

    xml = os.path.join(os.path.dirname(rcsssmj.__file__), 'resources', 'robots', 'T1', 'robot.xml')
    m = mujoco.MjModel.from_xml_path(xml)
    m.opt.timestep = 0.005
    m.opt.integrator = mujoco.mjtIntegrator.mjINT_EULER
    m.opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
    m.opt.iterations = 100
    m.opt.tolerance = 1e-8
    m.opt.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
    m.actuator_gainprm[:] = 0
    m.actuator_biasprm[:] = 0
    d = mujoco.MjData(m)
    root = m.joint('root')
    d.qpos[root.qposadr[0] + 2] = 20.0
    j = m.joint('Left_Ankle_Pitch')
    qa, va = j.qposadr[0], j.dofadr[0]
    lo = m.jnt_range[j.id][0]
    mujoco.mj_forward(m, d)
    print(f'ankle range {m.jnt_range[j.id]}, dof_invweight0 {m.dof_invweight0[va]:.6f}, '
          f'solref {m.jnt_solref[j.id]}, solimp {m.jnt_solimp[j.id]}')
    rows = []
    for cycle in range(45):
        d.qfrc_applied[va] = -20.0 if cycle < 30 else 0.0
        mujoco.mj_step(m, d, 4)
        rows.append((cycle + 1, d.qpos[qa] - lo, d.qvel[va]))
    for c, dist, v in rows:
        print(f'cycle {c:2d}  past the stop {dist:+.6f} rad  velocity {v:+.4f} rad/s')
    # Closed form of the rest state: R = (1-d)/d invweight0, k = 1/(d_max^2 tc^2 zeta^2).
    dmax, tc, zeta = 0.95, max(0.02, 2 * 0.005), 1.0
    k = 1 / (dmax ** 2 * tc ** 2 * zeta ** 2)
    r = (1 - dmax) / dmax * m.dof_invweight0[va]
    print(f'closed form at rest with f = 20 N m: {-r * 20 / (k * dmax):+.6f} rad')


if __name__ == '__main__':
    main()
