"""Pinocchio's frames and contact dynamics of Solo12 on a floating base (issue 23, items 2 and 5).

    /tmp/pyenv-k/bin/python benches/pinocchio/contact_reference.py   # rewrites benches/pinocchio/data/solo12_contacts.toml

Needs the `pin` wheel (4.1.0) and numpy. robots/solo12.urdf under
`pin.JointModelFreeFlyer()`, gravity (0, 0, -9.81), the frames FL_FOOT,
FR_FOOT, HL_FOOT, HR_FOOT in that order. At seeded states (numpy
default_rng(1223); the draws are in the code) it writes, every number the
shortest repr that round-trips the double:

- frame_placements: each foot's placement in the world (`data.oMf`), a
  row-major 4x4 homogeneous matrix;
- frame_jacobians: `getFrameJacobian(model, data, id, LOCAL_WORLD_ALIGNED)`,
  6 x 18 per foot, rows [v; w] of the foot origin in world axes, columns in
  the order of v (base twist in base axes, then the joints);
- frame_jacobians_dot_v: `getFrameClassicalAcceleration(..., LOCAL_WORLD_ALIGNED)`
  after `forwardKinematics(q, v, 0)`: [p-ddot; w-dot] of the foot origin at
  v-dot = 0, world axes (checked here against getFrameJacobianTimeVariation(LWA) v);
- contact_dynamics: `forwardDynamics(model, data, q, v, [0_6; tau], J_c, gamma)`
  with J_c the stacked 12 x 18 linear rows of the four LWA Jacobians and
  gamma = J_c-dot v + kd J_c v (kd = `baumgarte_kd` of the state, 1/s; 0 in
  most states): `ddq` (v-dot) and `lambda_c` (each foot's force exerted on the
  robot, world axes, N), solving M v-dot + b = S^T tau + J_c^T f,
  J_c v-dot + gamma = 0. Checked here against `constraintDynamics` with four
  3D `RigidConstraintModel`s (LOCAL_WORLD_ALIGNED) at kd = 0;
- impulse_dynamics: `impulseDynamics(model, data, q, v, J_c, 0.0)`, a
  perfectly inelastic impact of the four feet: `dq_after` (v+) and
  `impulse_c` (each foot's impulse on the robot, world axes, N s), solving
  M (v+ - v) = J_c^T impulse, J_c v+ = 0.
"""
import pathlib
import sys

import numpy as np
import pinocchio as pin

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent
FEET = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
STATES = 5
KD = [0.0, 0.0, 0.0, 0.0, 20.0]
LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def num(x):
    return repr(float(x))


def vec(xs):
    return "[" + ", ".join(num(x) for x in np.asarray(xs).ravel()) + "]"


def mat(m):
    return "[\n" + "".join(f"  {vec(row)},\n" for row in np.asarray(m)) + "]"


def stack(ms):
    return "[\n" + "".join(f"  {mat(m)},\n" for m in ms) + "]"


def main(out):
    model = pin.buildModelFromUrdf(str(REPO / "robots" / "solo12.urdf"), pin.JointModelFreeFlyer())
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    data = model.createData()
    ids = [model.getFrameId(f) for f in FEET]
    rng = np.random.default_rng(1223)
    lines = [f"# Written by benches/pinocchio/contact_reference.py with Pinocchio {pin.__version__}: see its docstring.",
             "# robots/solo12.urdf under JointModelFreeFlyer, gravity (0, 0, -9.81); frames and contacts: "
             + ", ".join(FEET) + ".",
             f"total_mass = {num(pin.computeTotalMass(model))}", ""]
    for k in range(STATES):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        q = np.concatenate([rng.uniform(-1.0, 1.0, 3), quat, rng.uniform(-1.5, 1.5, model.nv - 6)])
        v = rng.uniform(-2.0, 2.0, model.nv)
        tau = rng.uniform(-2.0, 2.0, model.nv - 6)
        pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
        pin.updateFramePlacements(model, data)
        placements = [data.oMf[i].homogeneous.copy() for i in ids]
        pin.computeJointJacobians(model, data, q)
        jacs = [pin.getFrameJacobian(model, data, i, LWA).copy() for i in ids]
        acc = [pin.getFrameClassicalAcceleration(model, data, i, LWA).vector.copy() for i in ids]
        pin.computeJointJacobiansTimeVariation(model, data, q, v)
        for i, a in zip(ids, acc):
            dj = pin.getFrameJacobianTimeVariation(model, data, i, LWA)
            assert np.abs(dj @ v - a).max() < 1e-10, (dj @ v, a)
        jc = np.vstack([j[:3] for j in jacs])
        drift = np.concatenate([a[:3] for a in acc])
        gamma = drift + KD[k] * (jc @ v)
        tau_full = np.concatenate([np.zeros(6), tau])
        vdot = pin.forwardDynamics(model, data, q, v, tau_full, jc, gamma, 0.0).copy()
        forces = data.lambda_c.copy()
        mass = pin.crba(model, data, q).copy()
        mass = np.triu(mass) + np.triu(mass, 1).T
        b = pin.rnea(model, data, q, v, np.zeros(model.nv))
        assert np.abs(mass @ vdot + b - tau_full - jc.T @ forces).max() < 1e-9
        assert np.abs(jc @ vdot + gamma).max() < 1e-9
        if KD[k] == 0.0:
            cms, cds = pin.StdVec_RigidConstraintModel(), pin.StdVec_RigidConstraintData()
            for i in ids:
                cms.append(pin.RigidConstraintModel(pin.ContactType.CONTACT_3D, model, model.frames[i].parentJoint,
                                                    model.frames[i].placement, LWA))
                cds.append(cms[-1].createData())
            pin.initConstraintDynamics(model, data, cms, cds)
            vdot2 = pin.constraintDynamics(model, data, q, v, tau_full, cms, cds)
            assert np.abs(vdot2 - vdot).max() < 1e-8 * max(1.0, np.abs(vdot).max()), (vdot2, vdot)
            assert np.abs(data.lambda_c - forces).max() < 1e-8 * max(1.0, np.abs(forces).max())
        v_after = pin.impulseDynamics(model, data, q, v, jc, 0.0, 0.0).copy()
        impulses = data.impulse_c.copy()
        assert np.abs(mass @ (v_after - v) - jc.T @ impulses).max() < 1e-9
        assert np.abs(jc @ v_after).max() < 1e-9
        lines += ["[[state]]", f"q = {vec(q)}", f"v = {vec(v)}", f"tau = {vec(tau)}",
                  f"baumgarte_kd = {num(KD[k])}",
                  f"frame_placements = {stack(placements)}", f"frame_jacobians = {stack(jacs)}",
                  f"frame_jacobians_dot_v = {mat(acc)}",
                  f"contact_accelerations = {vec(vdot)}", f"contact_forces = {mat(forces.reshape(4, 3))}",
                  f"impulse_velocities = {vec(v_after)}", f"impulses = {mat(impulses.reshape(4, 3))}", ""]
    (out / "solo12_contacts.toml").write_text("\n".join(lines))


if __name__ == "__main__":
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "data"
    out.mkdir(parents=True, exist_ok=True)
    main(out)
    print(f"wrote {out / 'solo12_contacts.toml'}")
