"""A floating base from Python (docs/floating-base.md, docs/contacts.md): Solo12 under
`Robot(path, floating_base=True, contacts=[feet])`, on the reference engine and compiled, against
Pinocchio 4.1.0's values committed in benches/pinocchio/data (rnea, crba, aba, the centre of
mass, A_G and Ȧ_G v of solo12_free_flyer.toml; the feet's placements, contact dynamics and
impulse dynamics of solo12_contacts.toml), to 1e-9 relative; and the identities that do not need
Pinocchio: integrate / difference invert each other, τ = M v̇ + b, the contacts hold."""

import tomllib

import numpy as np
import pytest

import kanegen
from conftest import ROOT, assert_close

SOLO = str(ROOT / "robots" / "solo12.urdf")
FEET = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
DATA = ROOT / "benches" / "pinocchio" / "data"
TOL = 1e-9
# Solo12's URDF gives ±10 rad joint limits, which loading warns about.
pytestmark = pytest.mark.filterwarnings("ignore:.*more than a full turn")


def solo12(compile, **options):
    return kanegen.Robot(SOLO, tip="FL_FOOT", floating_base=True, frames=FEET, contacts=FEET,
                         compile=compile, **options)


# What the compiled Solo12 compiles (`functions=`): the derivatives and the Coriolis matrix
# (two thirds of the C) are left out to keep the compile short; the reference engine has all.
COMPILED = ["torques", "mass_matrix", "bias", "forward_dynamics", "integrate", "difference", "frame_placements",
            "frame_jacobians", "center_of_mass", "centroidal_momentum_matrix", "centroidal_momentum_matrix_dot_v",
            "contact_dynamics", "impulse_dynamics"]


@pytest.fixture(scope="module", params=[False, True], ids=["reference", "compiled"])
def robot(request):
    r = solo12(request.param, functions=COMPILED) if request.param else solo12(False)
    assert r.engine == ("compiled" if request.param else "reference"), r.engine_info
    return r


def test_sizes_and_names(robot):
    assert robot.floating_base and (robot.dof, robot.nq, robot.nv, robot.nu) == (12, 19, 18, 12)
    assert robot.contact_names == FEET
    if robot.engine == "compiled":
        assert robot.functions == [f for f in robot.functions if f in COMPILED] and len(robot.functions) == len(COMPILED)
        with pytest.raises(AttributeError, match="functions="):
            robot.torques_derivatives(np.zeros(19), np.zeros(18), np.zeros(18))
    else:
        for f in ["integrate", "difference", "contact_dynamics", "impulse_dynamics", "torques_derivatives"]:
            assert f in robot.functions, f
    assert "regressor" not in robot.functions
    with pytest.raises(AttributeError, match="regressor"):
        robot.regressor(np.zeros(19), np.zeros(18), np.zeros(18))


def test_dynamics_equal_pinocchio(robot):
    states = tomllib.loads((DATA / "solo12_free_flyer.toml").read_text())["state"]
    assert len(states) >= 3
    for s in states:
        q, v, a, tau = (np.array(s[k]) for k in ("q", "v", "a", "tau"))
        assert_close(robot.torques(q, v, a), s["rnea"], TOL, "rnea")
        assert_close(robot.mass_matrix(q), s["mass_matrix"], TOL, "crba")
        assert_close(robot.forward_dynamics(q, v, tau[6:]), s["aba"], TOL, "aba")
        assert_close(robot.center_of_mass(q), s["center_of_mass"], TOL, "centerOfMass")
        assert_close(robot.centroidal_momentum_matrix(q), s["centroidal_momentum_matrix"], TOL, "ccrba")
        assert_close(robot.centroidal_momentum_matrix_dot_v(q, v), s["centroidal_momentum_matrix_dot_v"], TOL,
                     "dccrba")


def test_contacts_equal_pinocchio(robot):
    doc = tomllib.loads((DATA / "solo12_contacts.toml").read_text())
    for s in doc["state"]:
        q, v, tau = (np.array(s[k]) for k in ("q", "v", "tau"))
        # (The state with Baumgarte damping on the reference engine only: one compile is enough.)
        r = robot if s["baumgarte_kd"] == 0.0 else solo12(False, baumgarte=s["baumgarte_kd"])
        assert_close(r.frame_placements(q), s["frame_placements"], TOL, "oMf")
        assert_close(r.frame_jacobians(q), s["frame_jacobians"], TOL, "getFrameJacobian")
        vd, forces = r.contact_dynamics(q, v, tau)
        assert forces.shape == (4, 3)
        assert_close(vd, s["contact_accelerations"], TOL, "forwardDynamics ddq")
        assert_close(forces, s["contact_forces"], TOL, "lambda_c")
        after, impulses = r.impulse_dynamics(q, v)
        assert_close(after, s["impulse_velocities"], TOL, "impulseDynamics")
        assert_close(impulses, s["impulses"], TOL, "impulse_c")


def test_identities_on_batches(robot):
    rng = np.random.default_rng(23)
    b = 16
    quat = rng.normal(size=(b, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    q = np.hstack([rng.uniform(-1, 1, (b, 3)), quat, rng.uniform(-1.5, 1.5, (b, 12))])
    v, vd = rng.uniform(-1, 1, (b, 18)), rng.uniform(-2, 2, (b, 18))
    # difference(q, integrate(q, v, dt)) = v dt.
    q1 = robot.integrate(q, v, np.full(b, 0.3))
    assert q1.shape == (b, 19)
    assert_close(robot.difference(q, q1), 0.3 * v, 1e-12, "difference(integrate)")
    # τ = M v̇ + b, and forward dynamics inverts it on the joints.
    m, bias = robot.mass_matrix(q), robot.bias(q, v)
    tau = robot.torques(q, v, vd)
    assert_close(tau, np.einsum("bij,bj->bi", m, vd) + bias, 1e-10, "τ = M v̇ + b")
    free = robot.forward_dynamics(q, v, tau[:, 6:])
    assert_close(robot.torques(q, v, free)[:, 6:], tau[:, 6:], 1e-9, "rnea(aba)")
    assert_close(robot.torques(q, v, free)[:, :6], np.zeros((b, 6)), 1e-9, "no base wrench")


def test_bad_floating_input_is_a_clear_error():
    with pytest.raises(kanegen.KanegenError, match="NO_SUCH_FOOT"):
        kanegen.Robot(SOLO, floating_base=True, contacts=["NO_SUCH_FOOT"])
    with pytest.raises(kanegen.KanegenError, match="fixed base"):
        kanegen.Robot(SOLO, tip="FL_FOOT", contacts=FEET)
    with pytest.raises(kanegen.KanegenError, match="unknown function `torqes`"):
        kanegen.Robot(SOLO, floating_base=True, functions=["torqes"])
    with pytest.raises(kanegen.KanegenError, match="does not have `regressor`"):
        kanegen.Robot(SOLO, floating_base=True, functions=["regressor"])
    r = kanegen.Robot(SOLO, floating_base=True)
    with pytest.raises(ValueError, match="19"):
        r.torques(np.zeros(18), np.zeros(18), np.zeros(18))
