"""Every method of both engines, for the UR10, the Panda (URDF, hand, locked fingers) and a
tree, checked by the identities its values must satisfy: a transposed matrix, a swapped
argument or a misplaced part fails them. Tolerances: 1e-9 relative to max(1, |x|) for
identities through a solve or a product of matrices, 1e-6 for central differences."""

import numpy as np
import pytest
from conftest import assert_close, states

STATES = 4


@pytest.fixture(scope="module", params=["reference", "compiled"])
def robot(request, pair):
    return pair[0] if request.param == "reference" else pair[1]


def each(robot, count=STATES):
    q, qd, qdd = states(robot, count)
    return zip(q, qd, qdd)


def test_dynamics_equation(robot):
    """τ = M q̈ + b, g = b(q, 0), b = C q̇ + g, and kane_torques = torques."""
    for q, qd, qdd in each(robot):
        tau = robot.torques(q, qd, qdd)
        M, b = robot.mass_matrix(q), robot.bias(q, qd)
        assert_close(tau, M @ qdd + b, 1e-9, "tau = M qdd + b")
        assert_close(robot.gravity(q), robot.bias(q, np.zeros_like(q)), 1e-12, "g = b(q, 0)")
        assert_close(robot.coriolis_matrix(q, qd) @ qd + robot.gravity(q), b, 1e-9, "b = C qd + g")
        assert_close(robot.kane_torques(q, qd, qdd), tau, 1e-9, "Kane = Newton-Euler")
        assert_close(M, M.T, 1e-12, "M symmetric")
        assert np.linalg.eigvalsh(M).min() > 0, "M positive definite"


def test_forward_dynamics_inverts(robot):
    for q, qd, qdd in each(robot):
        tau = robot.torques(q, qd, qdd)
        assert_close(robot.forward_dynamics(q, qd, tau), qdd, 1e-9, "FD(ID(qdd)) = qdd")
        assert_close(robot.mass_matrix_inverse(q) @ robot.mass_matrix(q), np.eye(robot.dof), 1e-9, "M^-1 M = I")


def central(f, x, h=1e-6):
    """Columns: the central difference of f at x along each coordinate."""
    cols = []
    for i in range(len(x)):
        e = np.zeros_like(x)
        e[i] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.stack(cols, axis=-1)


def test_derivatives(robot):
    """∂τ/∂q, ∂τ/∂q̇ and ∂q̈/∂q, ∂q̈/∂q̇ against central differences; the values and M⁻¹ against
    the plain functions."""
    for q, qd, qdd in each(robot, 2):
        tau, dq, dqd = robot.torques_derivatives(q, qd, qdd)
        assert_close(tau, robot.torques(q, qd, qdd), 1e-12, "tau")
        assert_close(dq, central(lambda x: robot.torques(x, qd, qdd), q), 1e-6, "dtau/dq")
        assert_close(dqd, central(lambda x: robot.torques(q, x, qdd), qd), 1e-6, "dtau/dqd")
        t = robot.torques(q, qd, qdd)
        a, da_dq, da_dqd, minv = robot.forward_dynamics_derivatives(q, qd, t)
        assert_close(a, qdd, 1e-9, "qdd")
        assert_close(minv, robot.mass_matrix_inverse(q), 1e-12, "minv")
        assert_close(da_dq, central(lambda x: robot.forward_dynamics(x, qd, t), q), 1e-6, "dqdd/dq")
        assert_close(da_dqd, central(lambda x: robot.forward_dynamics(q, x, t), qd), 1e-6, "dqdd/dqd")


def test_kinematics(robot):
    """J's linear rows are ∂p/∂q of forward_kinematics' position; J̇ q̇ = jacobian_dot_qd."""
    for q, qd, _ in each(robot, 2):
        T = robot.forward_kinematics(q)
        assert T.shape == (4, 4) and np.allclose(T[3], [0, 0, 0, 1])
        J = robot.jacobian(q)
        assert J.shape == (6, robot.dof)
        assert_close(J[:3], central(lambda x: robot.forward_kinematics(x)[:3, 3], q), 1e-6, "J = dp/dq")
        assert_close(robot.jacobian_dot(q, qd) @ qd, robot.jacobian_dot_qd(q, qd), 1e-12, "Jdot qd")
        assert_close(robot.jacobian_dot(q, qd), central(lambda x: robot.jacobian(q + x[0] * qd), np.zeros(1))[..., 0],
                     1e-6, "Jdot = dJ/dt")


def test_all_terms_is_its_parts(robot):
    for q, qd, _ in each(robot, 2):
        t = robot.all_terms(q, qd)
        assert np.array_equal(t.forward_kinematics, robot.forward_kinematics(q))
        assert np.array_equal(t.jacobian, robot.jacobian(q))
        assert np.array_equal(t.mass_matrix, robot.mass_matrix(q))
        assert np.array_equal(t.bias, robot.bias(q, qd))
        assert np.array_equal(t.gravity, robot.gravity(q))
        assert np.array_equal(t.jacobian_dot_qd, robot.jacobian_dot_qd(q, qd))


def test_regressors(robot):
    """Y π = τ with the standard parameters, Y_b π_B = τ with the base parameters."""
    pi = robot.parameters
    base = robot.base_parameters_of(pi)
    assert base.shape == (robot.num_base_parameters,)
    # None of the three test robots has friction or armature, so τ = Y π holds exactly.
    for q, qd, qdd in each(robot, 2):
        Y = robot.regressor(q, qd, qdd)
        assert Y.shape == (robot.dof, 10 * robot.dof)
        Yb = robot.base_regressor(q, qd, qdd)
        assert_close(Yb @ base, Y @ pi, 1e-9, "Yb piB = Y pi")
        assert_close(Y @ pi, robot.torques(q, qd, qdd), 1e-9, "Y pi = tau")


def test_payload(robot):
    """A zero payload changes nothing; the payload terms are linear in the payload."""
    rng = np.random.default_rng(3)
    p1, p2 = rng.uniform(0, 1, 10), rng.uniform(0, 1, 10)
    z = np.zeros(10)
    for q, qd, qdd in each(robot, 2):
        assert_close(robot.torques_with_payload(q, qd, qdd, z), robot.torques(q, qd, qdd), 1e-12, "zero payload")
        assert_close(robot.gravity_with_payload(q, z), robot.gravity(q), 1e-12, "zero payload g")
        assert_close(robot.mass_matrix_with_payload(q, z), robot.mass_matrix(q), 1e-12, "zero payload M")
        assert_close(robot.bias_with_payload(q, qd, z), robot.bias(q, qd), 1e-12, "zero payload b")
        f = lambda p: robot.torques_with_payload(q, qd, qdd, p) - robot.torques(q, qd, qdd)  # noqa: E731
        assert_close(f(p1 + p2), f(p1) + f(p2), 1e-9, "linear in the payload")
        M = robot.mass_matrix_with_payload(q, p1)
        tau = robot.torques_with_payload(q, qd, qdd, p1)
        assert_close(robot.forward_dynamics_with_payload(q, qd, tau, p1), qdd, 1e-9, "FD with payload")
        assert_close(tau, M @ qdd + robot.bias_with_payload(q, qd, p1), 1e-9, "tau = M qdd + b with payload")


def test_task_space(robot):
    """Λ J M⁻¹ Jᵀ = I; the damped Λ at λ = 0 is Λ; the terms' fields by their definitions;
    manipulability's w = √det(J Jᵀ)."""
    if "task_space_inertia" not in robot.functions:
        assert robot.dof < 6 or "tree" in robot.name or robot.name == "two_finger_hand"
        with pytest.raises(AttributeError, match="does not have it"):
            robot.task_space_inertia(np.zeros(robot.dof))
        L = robot.task_space_inertia_damped(np.zeros(robot.dof), 0.1)
        assert L.shape == (6, 6) and np.all(np.isfinite(L))
        return
    for q, qd, _ in each(robot, 2):
        J, Minv = robot.jacobian(q), robot.mass_matrix_inverse(q)
        L = robot.task_space_inertia(q)
        assert_close(L @ (J @ Minv @ J.T), np.eye(6), 1e-8, "Lambda J M^-1 J^T = I")
        assert_close(robot.task_space_inertia_damped(q, 0.0), L, 1e-8, "damped at 0")
        t = robot.task_space_terms(q, qd)
        assert_close(t.inertia, L, 1e-9, "terms.inertia")
        assert np.array_equal(t.jacobian, J)
        Jbar = Minv @ J.T @ L
        assert_close(t.dynamically_consistent_inverse, Jbar, 1e-8, "Jbar")
        assert_close(t.nullspace_projector, np.eye(robot.dof) - J.T @ Jbar.T, 1e-8, "N")
        b, g = robot.bias(q, qd), robot.gravity(q)
        assert_close(t.gravity, L @ J @ Minv @ g, 1e-8, "task gravity")
        assert_close(t.bias, L @ (J @ Minv @ b - robot.jacobian_dot_qd(q, qd)), 1e-8, "task bias")
        w, ratio = robot.manipulability(q)
        assert isinstance(w, float) and 0 < ratio <= 1
        assert_close(w, np.sqrt(np.linalg.det(J @ J.T)), 1e-9, "Yoshikawa")


def test_inverse_kinematics(robot):
    """FK(IK(x)) = x for every valid slot; inverse_kinematics_near lands on the pose."""
    for q, _, _ in each(robot, 3):
        pose = robot.forward_kinematics(q)
        if "inverse_kinematics" in robot.functions:
            s = robot.inverse_kinematics(pose)
            assert s.q.shape == (8, robot.dof) and s.valid.dtype == bool and s.status.dtype == np.uint8
            assert np.array_equal(s.valid, s.status == 0)
            assert s.valid.any()
            for k in np.flatnonzero(s.valid):
                assert_close(robot.forward_kinematics(s.q[k]), pose, 1e-9, f"FK(IK) slot {k}")
        else:
            with pytest.raises(AttributeError, match="numerically"):
                robot.inverse_kinematics(pose)
        if robot.dof >= 6:
            near, found = robot.inverse_kinematics_near(pose, q + 0.05)
            assert found is True
            assert_close(robot.forward_kinematics(near), pose, 1e-6, "FK(near)")
