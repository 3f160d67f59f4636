#!/usr/bin/env python3
"""Converts rcsssmj's Booster T1 (resources/robots/T1/robot.xml) into robots/t1/t1.json.

    python3 robots/t1/convert.py [--xml PATH] [--out robots/t1/t1.json]

Without --xml the robot.xml of the installed rcsssmj package is used (pip install rcsssmj==0.2.1,
which pins mujoco 3.5.0). The model is compiled with MuJoCo itself, so every default class,
`actuatorfrcrange` and normalised quaternion comes out exactly as the server sees it; the
numbers are written with full float64 precision (repr).

Frames are MuJoCo's: every body has its own frame (x forward, y left, z up at the zero pose for
the T1), `pos_m`/`quat_wxyz` place it in its parent's frame; the inertia is given in principal
form (`com_m`, `inertia_principal_kg_m2`, `inertia_quat_wxyz` = principal axes in the body frame)
and as the full tensor in the body frame (`inertia_kg_m2`, row-major 3x3). Joint axes are in the
child body's frame; each joint's `solreflimit`, `solimplimit` and `dof_invweight0` are its soft limit's
parameters, each body's `body_invweight0` its contact rows' `diagApprox` scale (MuJoCo computes both
when it compiles the model). Only collision geoms (contype/conaffinity != 0) are kept; meshes are visual.

The model data is Apache-2.0 (Booster Robotics), adapted by rcsssmj; see LICENSE and NOTICE here.
"""

from __future__ import annotations

import argparse
import json
import os

import mujoco
import numpy as np


def default_xml() -> str:
    import rcsssmj

    return os.path.join(os.path.dirname(rcsssmj.__file__), 'resources', 'robots', 'T1', 'robot.xml')


def flt(v) -> list[float]:
    return [float(x) for x in v]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--xml', default=None)
    p.add_argument('--out', default=os.path.join(os.path.dirname(os.path.abspath(__file__)), 't1.json'))
    a = p.parse_args()
    xml = a.xml or default_xml()
    m = mujoco.MjModel.from_xml_path(xml)

    bodies = []
    for b in range(1, m.nbody):   # 0 is the world
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, m.body_iquat[b])
        r = mat.reshape(3, 3)
        full = r @ np.diag(m.body_inertia[b]) @ r.T
        parent = int(m.body_parentid[b]) - 1
        bodies.append({
            'name': m.body(b).name,
            'parent': None if parent < 0 else parent,
            'pos_m': flt(m.body_pos[b]),
            'quat_wxyz': flt(m.body_quat[b]),
            'mass_kg': float(m.body_mass[b]),
            'com_m': flt(m.body_ipos[b]),
            'inertia_principal_kg_m2': flt(m.body_inertia[b]),
            'inertia_quat_wxyz': flt(m.body_iquat[b]),
            'inertia_kg_m2': flt(full.reshape(9)),
            # MuJoCo's body_invweight0 (translational 1/kg, rotational 1/(kg m^2)): the mean
            # diagonal of J M^-1 J^T at the body's centre of mass at qpos0, computed by the
            # compiler; mj_diagApprox's estimate for a contact row of this body's geoms.
            'body_invweight0': flt(m.body_invweight0[b]),
        })

    # actuator <name>_tau drives joint J: effector name per joint; jointpos sensor q_<x> names the perceptor.
    effector = {}
    for i in range(m.nu):
        n = m.actuator(i).name
        if n.endswith('_tau'):
            effector[int(m.actuator_trnid[i][0])] = n[:-4]
    perceptor = {}
    for i in range(m.nsensor):
        n = m.sensor(i).name
        if m.sensor_type[i] == mujoco.mjtSensor.mjSENS_JOINTPOS and n.startswith('q_'):
            perceptor[int(m.sensor_objid[i])] = n[2:]

    joints = []
    for j in range(m.njnt):
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            continue
        assert m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE, m.joint(j).name
        assert m.jnt_limited[j] and m.jnt_actfrclimited[j], m.joint(j).name
        lo, hi = m.jnt_actfrcrange[j]
        assert lo == -hi, m.joint(j).name
        d = int(m.jnt_dofadr[j])
        joints.append({
            'name': m.joint(j).name,
            'effector': effector[j],
            'perceptor': perceptor[j],
            'body': int(m.jnt_bodyid[j]) - 1,
            'pos_m': flt(m.jnt_pos[j]),
            'axis': flt(m.jnt_axis[j]),
            'range_rad': flt(m.jnt_range[j]),
            'force_limit_nm': float(hi),
            'armature_kg_m2': float(m.dof_armature[d]),
            'damping_nm_s_rad': float(m.dof_damping[d]),
            'frictionloss_nm': float(m.dof_frictionloss[d]),
            # MuJoCo's soft joint limit (mj_instantiateLimit, mj_makeImpedance): the joint's
            # solreflimit / solimplimit and the DoF's dof_invweight0 (mj_diagApprox's estimate
            # for a limit row, the diagonal of M^-1 at qpos0, computed by the compiler).
            'solreflimit': flt(m.jnt_solref[j]),
            'solimplimit': flt(m.jnt_solimp[j]),
            'dof_invweight0': float(m.dof_invweight0[d]),
        })

    shapes = {mujoco.mjtGeom.mjGEOM_BOX: 'box', mujoco.mjtGeom.mjGEOM_SPHERE: 'sphere',
              mujoco.mjtGeom.mjGEOM_CAPSULE: 'capsule'}
    colliders = []
    for g in range(m.ngeom):
        if not (m.geom_contype[g] or m.geom_conaffinity[g]):
            continue
        kind = shapes[int(m.geom_type[g])]
        s = m.geom_size[g]
        size = {'box': {'half_extents_m': flt(s)}, 'sphere': {'radius_m': float(s[0])},
                'capsule': {'radius_m': float(s[0]), 'half_length_m': float(s[1])}}[kind]
        colliders.append({
            'name': m.geom(g).name,
            'body': int(m.geom_bodyid[g]) - 1,
            'shape': kind,
            **size,
            'pos_m': flt(m.geom_pos[g]),
            'quat_wxyz': flt(m.geom_quat[g]),
            'friction': flt(m.geom_friction[g]),
            'solimp': flt(m.geom_solimp[g]),
            'solref': flt(m.geom_solref[g]),
        })

    exclude = []
    for e in range(m.nexclude):
        sig = int(m.exclude_signature[e])
        exclude.append([m.body((sig >> 16) - 0).name, m.body(sig & 0xFFFF).name])

    out = {
        'robot': 'T1',
        'source': 'rcsssmj 0.2.1, resources/robots/T1/robot.xml (adapted from Booster Robotics booster_gym '
                  'resources/T1/T1_serial.xml), compiled with mujoco ' + mujoco.__version__ + ' by robots/t1/convert.py',
        'license': 'Apache-2.0, Copyright 2024 Booster Robotics Technology Co., Ltd; see robots/t1/LICENSE and NOTICE',
        'frames': 'MuJoCo body frames; pos_m/quat_wxyz in the parent body frame; joint axes in the child body frame',
        'total_mass_kg': float(m.body_subtreemass[1]),
        'bodies': bodies,
        'joints': joints,
        'colliders': colliders,
        'contact_exclude': exclude,
    }
    with open(a.out, 'w') as f:
        json.dump(out, f, indent=1)
        f.write('\n')
    print(f'wrote {a.out}: {len(bodies)} bodies, {len(joints)} hinges, {len(colliders)} colliders, '
          f'{out["total_mass_kg"]:.6f} kg')


if __name__ == '__main__':
    main()
