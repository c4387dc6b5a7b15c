"""Pinocchio's centroidal quantities at seeded states, fixed and floating base.

    /tmp/pyenv-k/bin/python benches/pinocchio/centroidal_reference.py   # rewrites data/centroidal.toml

Needs the `pin` wheel (4.1.0) and numpy. For robots/ur10.urdf and
robots/solo12.urdf with the root link welded to the world
(`pin.buildModelFromUrdf(path)`, no root joint; tables [[ur10]], [[solo12]])
and for robots/solo12.urdf under `pin.JointModelFreeFlyer()` (table
[[solo12_free_flyer]]; q, v in the conventions of quadruped_reference.py),
gravity (0, 0, -9.81):
`centerOfMass`, `jacobianCenterOfMass`, `ccrba`'s A_G and h_G, and
`dccrba`'s dA_G v, in the world frame (the root link's frame) about the
centre of mass, rows [linear; angular]; the total mass is that of the moving
links (Pinocchio's `data.mass[0]` after `centerOfMass`, which does not count
the universe's, i.e. the welded root link's, inertia; for the free flyer,
the base's included). codegen/tests/centroidal.rs
compares kanegen's rows against this file. Seed: numpy default_rng(4); every
number is the shortest repr that round-trips the double.
"""
import pathlib
import sys

import numpy as np
import pinocchio as pin

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent
ROBOTS = {"ur10": (REPO / "robots" / "ur10.urdf", False), "solo12": (REPO / "robots" / "solo12.urdf", False),
          "solo12_free_flyer": (REPO / "robots" / "solo12.urdf", True)}
STATES = 3


def vec(xs):
    return "[" + ", ".join(repr(float(x)) for x in np.asarray(xs).ravel()) + "]"


def mat(m):
    return "[\n" + "".join(f"  {vec(row)},\n" for row in np.asarray(m)) + "]"


def main(out):
    rng = np.random.default_rng(4)
    lines = [f"# Written by benches/pinocchio/centroidal_reference.py with Pinocchio {pin.__version__}: see its docstring.",
             "# World = the root link's frame for a fixed base; q in rad, qd in rad/s; A_G rows [linear; angular].", ""]
    for name, (path, free) in ROBOTS.items():
        model = pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer()) if free else pin.buildModelFromUrdf(str(path))
        model.gravity.linear = np.array([0.0, 0.0, -9.81])
        data = model.createData()
        for _ in range(STATES):
            q = rng.uniform(-1.5, 1.5, model.nq)
            if free:
                quat = rng.normal(size=4)
                q[3:7] = quat / np.linalg.norm(quat)
            v = rng.uniform(-2.0, 2.0, model.nv)
            com = pin.centerOfMass(model, data, q).copy()
            mass = data.mass[0]
            jcom = pin.jacobianCenterOfMass(model, data, q).copy()
            ag = pin.ccrba(model, data, q, v).copy()
            hg = data.hg.vector.copy()
            dag_v = pin.dccrba(model, data, q, v) @ v
            assert np.abs(ag @ v - hg).max() < 1e-12
            assert np.abs(ag[:3] - mass * jcom).max() < 1e-12
            lines += [f"[[{name}]]", f"total_mass = {mass!r}", f"q = {vec(q)}", f"qd = {vec(v)}",
                      f"center_of_mass = {vec(com)}", f"center_of_mass_jacobian = {mat(jcom)}",
                      f"centroidal_momentum_matrix = {mat(ag)}", f"centroidal_momentum = {vec(hg)}",
                      f"centroidal_momentum_matrix_dot_v = {vec(dag_v)}", ""]
    (out / "centroidal.toml").write_text("\n".join(lines))


if __name__ == "__main__":
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "data"
    out.mkdir(parents=True, exist_ok=True)
    main(out)
    print(f"wrote {out / 'centroidal.toml'}")
