"""The centroidal rows (docs/centroidal.md) on fixed-base robots: the UR10 URDF against
Pinocchio 4.1's centerOfMass, jacobianCenterOfMass, ccrba and dccrba (the values of
benches/pinocchio/centroidal_reference.py, committed), and identities on every test robot and
both engines: A_G's linear rows are m J_com, J_com q̇ and A_G q̈ + Ȧ_G q̇ are the time
derivatives of the centre of mass and of h_G = A_G q̇ (central differences)."""

import tomllib

import numpy as np
import pytest

import kanegen
from conftest import ROOT, assert_close, states

PINOCCHIO = ROOT / "benches" / "pinocchio" / "data" / "centroidal.toml"


@pytest.fixture(scope="module")
def ur10_urdf():
    path = str(ROOT / "robots" / "ur10.urdf")
    return kanegen.Robot(path, tip="tool0"), kanegen.Robot(path, tip="tool0", compile=True)


def test_centroidal_rows_equal_pinocchio(ur10_urdf):
    cases = tomllib.loads(PINOCCHIO.read_text())["ur10"]
    assert len(cases) == 3
    for robot in ur10_urdf:
        for case in cases:
            q, qd = np.array(case["q"]), np.array(case["qd"])
            assert_close(robot.center_of_mass(q), case["center_of_mass"], 1e-12, "center_of_mass")
            assert_close(robot.center_of_mass_jacobian(q), case["center_of_mass_jacobian"], 1e-12, "J_com")
            ag = robot.centroidal_momentum_matrix(q)
            assert ag.shape == (6, 6)
            assert_close(ag, case["centroidal_momentum_matrix"], 1e-12, "A_G")
            assert_close(ag @ qd, case["centroidal_momentum"], 1e-12, "h_G")
            assert_close(robot.centroidal_momentum_matrix_dot_v(q, qd), case["centroidal_momentum_matrix_dot_v"],
                         1e-12, "dA_G v")
            m = case["total_mass"]
            assert_close(ag[:3], m * robot.center_of_mass_jacobian(q), 1e-12, "A_G linear rows = m J_com")


def test_centroidal_identities(pair):
    reference, compiled, name = pair
    q, qd, qdd = states(reference, 5, seed=11)
    h = 1e-6
    for robot in (reference, compiled):
        com, jcom, ag = robot.center_of_mass(q), robot.center_of_mass_jacobian(q), robot.centroidal_momentum_matrix(q)
        n = reference.dof
        assert com.shape == (5, 3) and jcom.shape == (5, 3, n) and ag.shape == (5, 6, n)
        # A_G's linear rows are m J_com, the same m at every state.
        m = np.einsum("kij,kij->k", ag[:, :3], jcom) / np.einsum("kij,kij->k", jcom, jcom)
        assert m.min() > 0.1 and np.ptp(m) < 1e-12 * m.max(), (name, m)
        assert_close(ag[:, :3], m[:, None, None] * jcom, 1e-12, f"{name}: A_G linear rows")
        # ċ = J_com q̇.
        numeric = (robot.center_of_mass(q + h * qd) - robot.center_of_mass(q - h * qd)) / (2 * h)
        assert_close(np.einsum("kij,kj->ki", jcom, qd), numeric, 1e-7, f"{name}: J_com q̇")
        # ḣ_G = A_G q̈ + Ȧ_G q̇ along (q, q̇) + t (q̇, q̈).
        def momentum(t):
            return np.einsum("kij,kj->ki", robot.centroidal_momentum_matrix(q + t * qd), qd + t * qdd)
        numeric = (momentum(h) - momentum(-h)) / (2 * h)
        analytic = np.einsum("kij,kj->ki", ag, qdd) + robot.centroidal_momentum_matrix_dot_v(q, qd)
        assert_close(analytic, numeric, 1e-6, f"{name}: A_G q̈ + Ȧ_G q̇")
    assert_close(compiled.centroidal_momentum_matrix(q), reference.centroidal_momentum_matrix(q), 1e-12,
                 f"{name}: compiled vs reference A_G")
    assert_close(compiled.centroidal_momentum_matrix_dot_v(q, qd), reference.centroidal_momentum_matrix_dot_v(q, qd),
                 1e-12, f"{name}: compiled vs reference dA_G v")
