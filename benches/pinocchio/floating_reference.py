#!/usr/bin/env python3
"""Pinocchio's floating-base values for kanegen's cross-check.

Loads a URDF with `pinocchio.buildModelFromUrdf(path, JointModelFreeFlyer())`
and, at a few seeded states, writes Pinocchio's `rnea`, `crba` (made
symmetric), `nonLinearEffects`, `computeGeneralizedGravity`, `aba`,
`integrate`, `difference`, and the placement and `LOCAL_WORLD_ALIGNED`
Jacobian of the frame `TIP` to a TOML file that
`codegen/tests/floating_pinocchio.rs` compares kanegen's recursive
reference and generated code with (to 1e-9 relative).

Conventions (Pinocchio's, which kanegen's floating base follows):
q = [x, y, z, qx, qy, qz, qw, joints...], v = [v; w] of the base in base
axes then the joint rates, torques' first six entries the base wrench
[f; n] in base axes. Joints are written in Pinocchio's order, which is the
URDF's depth-first order, as kanegen's.

Usage (pinocchio 4.1.0):
  /tmp/pyenv-k/bin/python benches/pinocchio/floating_reference.py \
      codegen/tests/data/floating/tree.urdf codegen/tests/data/floating/tree_pinocchio.toml
"""

import sys

import numpy as np
import pinocchio as pin

STATES = 5
SEED = 20261221


def row(values):
    return "[" + ", ".join(repr(float(v)) for v in values) + "]"


TIP = "shank_b"


def main(urdf, out):
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    tip = model.getFrameId(TIP)
    data = model.createData()
    rng = np.random.default_rng(SEED)
    n = model.nv - 6
    lines = [
        "# Written by benches/pinocchio/floating_reference.py with pinocchio "
        + pin.__version__ + f", seed {SEED}; do not edit.",
        f"urdf = {urdf!r}".replace("'", '"'),
        f"joints = [{', '.join(repr(str(name)).replace(chr(39), chr(34)) for name in model.names[2:])}]",
        f"gravity = {row(model.gravity.linear)}",
        f'tip = "{TIP}"',
        "",
    ]
    for _ in range(STATES):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        q = np.concatenate([rng.uniform(-1, 1, 3), quat, rng.uniform(-1.5, 1.5, n)])
        v = rng.uniform(-2, 2, model.nv)
        a = rng.uniform(-5, 5, model.nv)
        tau = rng.uniform(-10, 10, n)
        dt = rng.uniform(0.1, 0.8)
        quat1 = rng.normal(size=4)
        quat1 /= np.linalg.norm(quat1)
        q1 = np.concatenate([rng.uniform(-1, 1, 3), quat1, rng.uniform(-1.5, 1.5, n)])
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        fk = data.oMf[tip].homogeneous
        jac = pin.getFrameJacobian(model, data, tip, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        m = pin.crba(model, data, q).copy()
        m = np.triu(m) + np.triu(m, 1).T
        lines += [
            "[[state]]",
            f"q = {row(q)}",
            f"v = {row(v)}",
            f"a = {row(a)}",
            f"tau = {row(tau)}",
            f"dt = {dt!r}",
            f"q1 = {row(q1)}",
            f"rnea = {row(pin.rnea(model, data, q, v, a))}",
            f"bias = {row(pin.nonLinearEffects(model, data, q, v))}",
            f"gravity_torques = {row(pin.computeGeneralizedGravity(model, data, q))}",
            f"aba = {row(pin.aba(model, data, q, v, np.concatenate([np.zeros(6), tau])))}",
            f"integrate = {row(pin.integrate(model, q, v * dt))}",
            f"difference = {row(pin.difference(model, q, q1))}",
            "crba = [" + ", ".join(row(r) for r in m) + "]",
            "forward_kinematics = [" + ", ".join(row(r) for r in fk) + "]",
            "jacobian = [" + ", ".join(row(r) for r in jac) + "]",
            "",
        ]
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
