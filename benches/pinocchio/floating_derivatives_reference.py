#!/usr/bin/env python3
"""Pinocchio's floating-base derivatives for kanegen's cross-check.

Loads a URDF with `pinocchio.buildModelFromUrdf(path, JointModelFreeFlyer())`
and, at seeded states, writes to a TOML file that
`codegen/tests/floating_derivatives_pinocchio.rs` compares kanegen's
recursive reference, traced graph and generated Rust with (1e-9 relative):

- `computeRNEADerivatives(q, v, a)`: rnea_dq, rnea_dv, rnea_da (NV x NV);
- `computeABADerivatives(q, v, [0; tau])`: aba (v-dot), aba_dq, aba_dv, and
  aba_dtau, the joints' NU columns of Minv (Pinocchio fills its upper
  triangle; it is mirrored here);
- `computeCoriolisMatrix(q, v)`: coriolis (NV x NV);
- `getFrameJacobianTimeVariation(..., TIP, LOCAL_WORLD_ALIGNED)` after
  `computeJointJacobiansTimeVariation(q, v)`: jacobian_dot (6 x NV);
- `getFrameClassicalAcceleration(..., TIP, LOCAL_WORLD_ALIGNED)` after
  `forwardKinematics(q, v, 0)`: jacobian_dot_qd = [linear; angular].

Derivatives with respect to q are Pinocchio's, in the tangent space: column
j is d/de f(integrate(q, e * e_j)) at e = 0 (NV columns). Matrices are
row-major, [i][j] = d f_i / d x_j. Conventions as floating_reference.py.

Usage (pinocchio 4.1.0):
  /tmp/pyenv-k/bin/python benches/pinocchio/floating_derivatives_reference.py \\
      codegen/tests/data/floating/tree.urdf shank_b \\
      codegen/tests/data/floating/tree_derivatives_pinocchio.toml
  /tmp/pyenv-k/bin/python benches/pinocchio/floating_derivatives_reference.py \\
      robots/solo12.urdf FL_FOOT \\
      codegen/tests/data/floating/solo12_derivatives_pinocchio.toml
"""

import sys

import numpy as np
import pinocchio as pin

STATES = 4
SEED = 2312


def row(values):
    return "[" + ", ".join(repr(float(v)) for v in np.asarray(values).ravel()) + "]"


def mat(m):
    return "[" + ", ".join(row(r) for r in np.asarray(m)) + "]"


def main(urdf, tip, out):
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    data = model.createData()
    fid = model.getFrameId(tip)
    rng = np.random.default_rng(SEED)
    n = model.nv - 6
    lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    lines = [
        "# Written by benches/pinocchio/floating_derivatives_reference.py with pinocchio "
        + pin.__version__ + f", seed {SEED}; do not edit.",
        f'urdf = "{urdf}"',
        "joints = [" + ", ".join(f'"{name}"' for name in model.names[2:]) + "]",
        f"gravity = {row(model.gravity.linear)}",
        f'tip = "{tip}"',
        "",
    ]
    for _ in range(STATES):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        q = np.concatenate([rng.uniform(-1, 1, 3), quat, rng.uniform(-1.5, 1.5, n)])
        v = rng.uniform(-2, 2, model.nv)
        a = rng.uniform(-5, 5, model.nv)
        tau = rng.uniform(-10, 10, n)
        dq, dv, da = (x.copy() for x in pin.computeRNEADerivatives(model, data, q, v, a))
        da = np.triu(da) + np.triu(da, 1).T
        full = np.concatenate([np.zeros(6), tau])
        ddq = pin.aba(model, data, q, v, full).copy()
        fdq, fdv, minv = (x.copy() for x in pin.computeABADerivatives(model, data, q, v, full))
        minv = np.triu(minv) + np.triu(minv, 1).T
        c = pin.computeCoriolisMatrix(model, data, q, v).copy()
        pin.computeJointJacobiansTimeVariation(model, data, q, v)
        pin.updateFramePlacements(model, data)
        jdot = pin.getFrameJacobianTimeVariation(model, data, fid, lwa).copy()
        pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
        pin.updateFramePlacements(model, data)
        acc = pin.getFrameClassicalAcceleration(model, data, fid, lwa)
        lines += [
            "[[state]]",
            f"q = {row(q)}",
            f"v = {row(v)}",
            f"a = {row(a)}",
            f"tau = {row(tau)}",
            f"rnea = {row(pin.rnea(model, data, q, v, a))}",
            f"rnea_dq = {mat(dq)}",
            f"rnea_dv = {mat(dv)}",
            f"rnea_da = {mat(da)}",
            f"aba = {row(ddq)}",
            f"aba_dq = {mat(fdq)}",
            f"aba_dv = {mat(fdv)}",
            f"aba_dtau = {mat(minv[:, 6:])}",
            f"coriolis = {mat(c)}",
            f"jacobian_dot = {mat(jdot)}",
            f"jacobian_dot_qd = {row(np.concatenate([acc.linear, acc.angular]))}",
            "",
        ]
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
