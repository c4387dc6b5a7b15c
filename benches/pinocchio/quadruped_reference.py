"""Pinocchio's reference values for the legged robots of issue 23, at seeded states.

    python3 benches/pinocchio/quadruped_reference.py        # rewrites benches/pinocchio/data/*.toml

Needs the `pin` wheel (4.1.0, as run.sh installs it) and numpy; nothing else.
Writes two files under benches/pinocchio/data/, every number the shortest
repr that round-trips the double:

- fixed_base_crba.toml: the fixed-base mass matrix (root link welded to the
  world, no root joint: `pin.buildModelFromUrdf(path)`) of robots/solo12.urdf
  and robots/g1.urdf at seeded q, the whole symmetric matrix (crba's upper
  triangle mirrored). tests/legged_robots.rs compares kanegen's against it.
- solo12_free_flyer.toml: Solo12 under `pin.JointModelFreeFlyer()`, gravity
  (0, 0, -9.81), at seeded states: rnea, the mass matrix, aba, the centre
  of mass, ccrba's A_G and h_G, and dccrba's dA_G v. For the generator's
  floating base (issue 23) to test against.

Conventions (Pinocchio's, the ones issue 23 adopts):
- q = [x, y, z, qx, qy, qz, qw, joints]: the base origin in the world, the
  unit quaternion of the base orientation (world from base), then the 12
  joint angles in Pinocchio's (and kanegen's) order: depth-first from the
  root, children in the order their joints appear in the URDF
  (FL_HAA, FL_HFE, FL_KFE, FR_..., HL_..., HR_...).
- v = [v_x, v_y, v_z, w_x, w_y, w_z, joint rates]: the base twist in the
  base frame (linear velocity of the base origin, then angular velocity,
  both in base axes); a the same layout (Pinocchio's spatial acceleration
  of the base, not the classical one).
- rnea = [f; n] the base wrench about the base origin in base axes, then the
  joint torques (N, N m); aba = v-dot for tau = [0_6, joint torques].
- A_G (6 x 18), h_G = A_G v = [m c-dot; k_G], dA_G v: world axes, about the
  centre of mass, rows [linear; angular]. com in the world frame (m).
- Seeds: numpy default_rng(23) for the fixed base, default_rng(2023) for the
  free flyer; the draws are in the code below.
"""
import pathlib
import sys

import numpy as np
import pinocchio as pin

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent
ROBOTS = {"solo12": REPO / "robots" / "solo12.urdf", "g1": REPO / "robots" / "g1.urdf"}
FIXED_STATES = 4
FREE_STATES = 4


def num(x):
    return repr(float(x))


def vec(xs):
    return "[" + ", ".join(num(x) for x in np.asarray(xs).ravel()) + "]"


def mat(m):
    return "[\n" + "".join(f"  {vec(row)},\n" for row in np.asarray(m)) + "]"


def symmetric_crba(model, data, q):
    m = pin.crba(model, data, q).copy()
    return np.triu(m) + np.triu(m, 1).T


def fixed_base(out):
    rng = np.random.default_rng(23)
    lines = [f"# Written by benches/pinocchio/quadruped_reference.py with Pinocchio {pin.__version__}: see its docstring.",
             "# Fixed base (the root link welded to the world); mass_matrix[i][j] in kg m^2, q in rad.", ""]
    for name, path in ROBOTS.items():
        model = pin.buildModelFromUrdf(str(path))
        data = model.createData()
        lines.append(f"# {name}: {model.nv} joints, moving mass {sum(i.mass for i in model.inertias[1:]):.6f} kg")
        for _ in range(FIXED_STATES):
            q = rng.uniform(-1.5, 1.5, model.nq)
            lines += [f"[[{name}]]", f"q = {vec(q)}", f"mass_matrix = {mat(symmetric_crba(model, data, q))}", ""]
    (out / "fixed_base_crba.toml").write_text("\n".join(lines))


def free_flyer(out):
    model = pin.buildModelFromUrdf(str(ROBOTS["solo12"]), pin.JointModelFreeFlyer())
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    data = model.createData()
    rng = np.random.default_rng(2023)
    lines = [f"# Written by benches/pinocchio/quadruped_reference.py with Pinocchio {pin.__version__}: see its docstring",
             "# for the conventions. robots/solo12.urdf under JointModelFreeFlyer, gravity (0, 0, -9.81).",
             f"total_mass = {num(pin.computeTotalMass(model))}", ""]
    for _ in range(FREE_STATES):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        q = np.concatenate([rng.uniform(-1.0, 1.0, 3), quat, rng.uniform(-1.5, 1.5, model.nv - 6)])
        v = rng.uniform(-2.0, 2.0, model.nv)
        a = rng.uniform(-5.0, 5.0, model.nv)
        tau = np.concatenate([np.zeros(6), rng.uniform(-2.0, 2.0, model.nv - 6)])
        rnea = pin.rnea(model, data, q, v, a).copy()
        mass = symmetric_crba(model, data, q)
        aba = pin.aba(model, data, q, v, tau).copy()
        com = pin.centerOfMass(model, data, q).copy()
        ag = pin.ccrba(model, data, q, v).copy()
        hg = data.hg.vector.copy()
        dag_v = pin.dccrba(model, data, q, v) @ v
        # Consistency of what is written: rnea = M a + b, aba inverts rnea, h_G = A_G v.
        b = pin.rnea(model, data, q, v, np.zeros(model.nv))
        assert np.abs(mass @ a + b - rnea).max() < 1e-10 * max(1.0, np.abs(rnea).max())
        assert np.abs(pin.rnea(model, data, q, v, aba) - tau).max() < 1e-9
        assert np.abs(ag @ v - hg).max() < 1e-12
        lines += ["[[state]]", f"q = {vec(q)}", f"v = {vec(v)}", f"a = {vec(a)}", f"tau = {vec(tau)}",
                  f"rnea = {vec(rnea)}", f"mass_matrix = {mat(mass)}", f"aba = {vec(aba)}",
                  f"center_of_mass = {vec(com)}", f"centroidal_momentum_matrix = {mat(ag)}",
                  f"centroidal_momentum = {vec(hg)}", f"centroidal_momentum_matrix_dot_v = {vec(dag_v)}", ""]
    (out / "solo12_free_flyer.toml").write_text("\n".join(lines))


if __name__ == "__main__":
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "data"
    out.mkdir(parents=True, exist_ok=True)
    fixed_base(out)
    free_flyer(out)
    print(f"wrote {out / 'fixed_base_crba.toml'} and {out / 'solo12_free_flyer.toml'}")
