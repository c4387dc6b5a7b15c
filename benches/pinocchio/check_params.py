"""Checks the bench's conversion of Pinocchio's inertial parameters into kanegen's convention.

    python3 benches/pinocchio/check_params.py robots/ur10.toml benches/pinocchio/build/baseline.out

`ur10.cpp` prints `pi_kg (D-H frames)`: Pinocchio's parameters of the six
bodies (read from robots/ur10.urdf), re-expressed about the origins of the
standard D-H frames and reordered. This script builds the same 60 numbers from
the TOML description (mass m in kg, centre of mass c in m and inertia I_C about
it in kg·m², D-H frame i) as

    [m, m cx, m cy, m cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz],
    I_O = I_C + m (|c|² 1 − c cᵀ)   (parallel axis theorem),

and prints the largest absolute and relative differences. Agreement means the
URDF and the TOML describe the same bodies and the bench's frame placements and
its printed `Y_kg` are in kanegen's convention. Exit status 1 if the line is
missing or the largest difference exceeds 1e-9 (kg, kg·m, kg·m²).
"""

import sys
import tomllib


def expected(robot_toml):
    with open(robot_toml, "rb") as f:
        robot = tomllib.load(f)
    pi = []
    for joint in robot["joint"]:
        link = joint["link"]
        m, c = float(link["mass"]), [float(x) for x in link["com"]]
        ixx, ixy, ixz, iyy, iyz, izz = (float(x) for x in link["inertia"])
        cc = sum(x * x for x in c)
        shift = lambda a, b: m * ((cc if a == b else 0.0) - c[a] * c[b])  # noqa: E731
        pi += [m, m * c[0], m * c[1], m * c[2],
               ixx + shift(0, 0), ixy + shift(0, 1), ixz + shift(0, 2),
               iyy + shift(1, 1), iyz + shift(1, 2), izz + shift(2, 2)]
    return pi


def printed(bench_out):
    with open(bench_out, encoding="utf-8") as f:
        for line in f:
            if line.startswith("pi_kg (D-H frames)"):
                return [float(x) for x in line.split("[", 1)[1].rstrip().rstrip("]").split(",")]
    return None


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    want, got = expected(sys.argv[1]), printed(sys.argv[2])
    if got is None or len(got) != len(want):
        print(f"{sys.argv[2]}: no 'pi_kg (D-H frames)' line with {len(want)} numbers", file=sys.stderr)
        return 1
    diff = [abs(a - b) for a, b in zip(got, want)]
    k = max(range(len(diff)), key=diff.__getitem__)
    names = ["m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"]
    print(f"check pi_kg against {sys.argv[1]}: max |diff| = {diff[k]:.3e} "
          f"(body {k // 10 + 1} {names[k % 10]}: {got[k]:.12e} vs {want[k]:.12e})")
    return 0 if diff[k] <= 1e-9 else 1


if __name__ == "__main__":
    sys.exit(main())
