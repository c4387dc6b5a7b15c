"""What a call accepts and refuses: anything that converts to float64 without loss gives the
float64 call's result; other dtypes raise TypeError; wrong shapes, non-finite values and
mismatched batches raise ValueError naming the argument and the expected shape; bad robot
files raise KanegenError with the command line's file:line message."""

import pathlib

import numpy as np
import pytest
import kanegen
from conftest import ROOT, load

Q = np.array([0.1, -0.2, 0.3, -0.4, 0.5, -0.6])


@pytest.fixture(scope="module", params=["reference", "compiled"])
def ur10(request):
    return load("ur10", compile=request.param == "compiled")


def test_lossless_conversions_equal_the_float64_call(ur10):
    q32 = np.array([0.25, -0.5, 0.75, -1.0, 1.25, -1.5], dtype=np.float32)
    expected = ur10.torques(q32.astype(np.float64), Q, Q)
    assert np.array_equal(ur10.torques(q32, Q, Q), expected)
    assert np.array_equal(ur10.torques(list(q32.astype(float)), Q, Q), expected)
    assert np.array_equal(ur10.torques(tuple(q32.astype(float)), Q, Q), expected)
    ints = np.array([1, 0, -1, 2, 0, 1])
    for dtype in (np.int8, np.int16, np.int32, np.int64, np.uint8):
        x = np.abs(ints).astype(dtype) if dtype == np.uint8 else ints.astype(dtype)
        assert np.array_equal(ur10.gravity(x), ur10.gravity(x.astype(np.float64))), dtype
    # Not contiguous: every other column of a (2, 12) array.
    wide = np.repeat(Q[None, :], 2, axis=0).repeat(2, axis=1)[:, ::2]
    assert not wide.flags.c_contiguous
    assert np.array_equal(ur10.mass_matrix(wide), ur10.mass_matrix(np.ascontiguousarray(wide)))
    # Fortran order.
    f = np.asfortranarray(np.stack([Q, 2 * Q]))
    assert np.array_equal(ur10.mass_matrix(f), ur10.mass_matrix(np.ascontiguousarray(f)))
    # lambda as a Python float, an int, a numpy scalar.
    a = ur10.task_space_inertia_damped(Q, 0.5)
    assert np.array_equal(ur10.task_space_inertia_damped(Q, np.float64(0.5)), a)
    assert np.array_equal(ur10.task_space_inertia_damped(Q, 1), ur10.task_space_inertia_damped(Q, 1.0))


def test_results_are_float64_of_the_rust_shapes(ur10):
    assert ur10.torques(Q, Q, Q).shape == (6,)
    assert ur10.mass_matrix(Q).shape == (6, 6) and ur10.mass_matrix(Q).dtype == np.float64
    assert ur10.forward_kinematics(Q).shape == (4, 4)
    assert ur10.jacobian(Q).shape == (6, 6)
    B = np.stack([Q] * 3)
    assert ur10.mass_matrix(B).shape == (3, 6, 6)
    tau, dq, dqd = ur10.torques_derivatives(B, B, B)
    assert tau.shape == (3, 6) and dq.shape == (3, 6, 6) and dqd.shape == (3, 6, 6)
    w, r = ur10.manipulability(B)
    assert w.shape == (3,) and r.shape == (3,)
    t = ur10.task_space_terms(B, B)
    assert t.dynamically_consistent_inverse.shape == (3, 6, 6) and t.bias.shape == (3, 6)
    s = ur10.inverse_kinematics(ur10.forward_kinematics(B))
    assert s.q.shape == (3, 8, 6) and s.valid.shape == (3, 8) and s.status.shape == (3, 8)
    q, found = ur10.inverse_kinematics_near(ur10.forward_kinematics(B), B)
    assert q.shape == (3, 6) and found.dtype == bool and found.all()


@pytest.mark.parametrize("bad, what", [
    (np.array([1 + 2j] * 6), "complex"),
    (np.array([True] * 6), "bool"),
    (np.array(["a"] * 6), "<U1"),
    (np.array([1.0] * 6, dtype=np.longdouble), "float128"),
    ([object()] * 6, "object"),
])
def test_other_dtypes_raise_type_error(ur10, bad, what):
    if what == "float128" and np.dtype(np.longdouble).itemsize <= 8:
        pytest.skip("long double is float64 on this platform")
    with pytest.raises(TypeError, match=r"torques: `qd`"):
        ur10.torques(Q, bad, Q)


def test_integers_beyond_2_53_raise_type_error(ur10):
    with pytest.raises(TypeError, match=r"beyond 2\^53"):
        ur10.gravity(np.array([2**60, 0, 0, 0, 0, 0], dtype=np.int64))


@pytest.mark.parametrize("shape", [(5,), (6, 1), (2, 3, 6), ()])
def test_wrong_shapes_raise_value_error(ur10, shape):
    x = np.zeros(shape)
    with pytest.raises(ValueError, match=r"torques: `qdd` has shape .*; expected \(6,\) for one state or \(B, 6\) for a batch"):
        ur10.torques(Q, Q, x)


def test_pose_shape_and_lambda_shape(ur10):
    with pytest.raises(ValueError, match=r"`pose` has shape \(16,\); expected \(4, 4\) for one state or \(B, 4, 4\)"):
        ur10.inverse_kinematics(np.zeros(16))
    with pytest.raises(ValueError, match=r"`lambda_` has shape \(2, 2\); expected \(\) for one state or \(B,\)"):
        ur10.task_space_inertia_damped(Q, np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"`q` is one state but `lambda_` is a batch of 2"):
        ur10.task_space_inertia_damped(Q, np.array([0.1, 0.2]))


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_raises_value_error(ur10, value):
    x = Q.copy()
    x[3] = value
    with pytest.raises(ValueError, match=r"mass_matrix: `q` is not finite \(.* at entry 3\)"):
        ur10.mass_matrix(x)
    B = np.stack([Q, x])
    with pytest.raises(ValueError, match=r"`qd` is not finite \(.* at state 1, entry 3\)"):
        ur10.bias(np.stack([Q, Q]), B)


def test_batches_must_match(ur10):
    with pytest.raises(ValueError, match=r"`q` is a batch of 2 but `qd` is a batch of 3; .*no broadcasting"):
        ur10.bias(np.zeros((2, 6)), np.zeros((3, 6)))
    with pytest.raises(ValueError, match=r"`q` is one state but `qd` is a batch of 2"):
        ur10.bias(np.zeros(6), np.zeros((2, 6)))


def test_overflowing_results_raise(ur10):
    with pytest.raises(ValueError, match=r"torques: the result is not finite"):
        ur10.torques(Q, np.full(6, 1e200), Q)


def test_empty_batch(ur10):
    assert ur10.mass_matrix(np.zeros((0, 6))).shape == (0, 6, 6)


BAD = ROOT / "codegen" / "tests" / "data" / "bad"


def test_bad_robot_files_give_the_cli_message(tmp_path):
    urdf = tmp_path / "typo.urdf"
    urdf.write_text(
        '<robot name="r">\n  <link name="a"/>\n  <link name="b"/>\n'
        '  <joint name="j" type="revolutee">\n    <parent link="a"/>\n    <child link="b"/>\n  </joint>\n</robot>\n'
    )
    with pytest.raises(kanegen.KanegenError, match=r"typo\.urdf:4: .*revolutee"):
        kanegen.Robot(str(urdf))
    with pytest.raises(kanegen.KanegenError, match=r"mimic joints are not supported unless locked"):
        kanegen.Robot(str(pathlib.Path(__file__).parent / "data" / "panda.urdf"), tip="panda_hand")
    with pytest.raises(kanegen.KanegenError, match=r"nonexistent\.toml"):
        kanegen.Robot(str(tmp_path / "nonexistent.toml"))
    # Every case of the generator's own list of refused files raises, with its file's name.
    # (f32_overflow.toml is refused only for an f32 module, which the package does not build.)
    cases = [c for c in sorted(BAD.glob("*.toml")) + sorted(BAD.glob("*.urdf")) if c.name != "f32_overflow.toml"]
    assert len(cases) >= 10
    for case in cases:
        with pytest.raises(kanegen.KanegenError, match=case.name.replace(".", r"\.")):
            kanegen.Robot(str(case), strict=True)


def test_a_floating_joint_at_the_root_is_a_floating_base():
    # A URDF `floating` joint at the root makes a floating base, as `floating_base=True` does
    # (test_floating.py has the values).
    tree = ROOT / "codegen" / "tests" / "data" / "floating" / "tree_world.urdf"
    robot = kanegen.Robot(str(tree))
    assert robot.floating_base and robot.nq == robot.dof + 7 and robot.nv == robot.dof + 6
    q = np.zeros(robot.nq)
    q[6] = 1.0
    assert robot.torques(q, np.zeros(robot.nv), np.zeros(robot.nv)).shape == (robot.nv,)


def test_integrate_and_difference_are_only_for_a_floating_base():
    ur10 = kanegen.Robot.ur10()
    assert "integrate" not in ur10.functions and "difference" not in ur10.functions
    with pytest.raises(AttributeError, match=r"integrate: only for a floating base: `Robot\(path, floating_base=True\)`"):
        ur10.integrate(np.zeros(6), np.zeros(6), 0.01)
    with pytest.raises(AttributeError, match=r"difference: only for a floating base"):
        ur10.difference(np.zeros(6), np.zeros(6))
    assert "contact_dynamics" not in ur10.functions
    with pytest.raises(AttributeError, match=r"contact_dynamics: only for a floating base with contacts"):
        ur10.contact_dynamics(np.zeros(6), np.zeros(6), np.zeros(6))


def test_strict_turns_warnings_into_errors(tmp_path):
    urdf = tmp_path / "axis.urdf"
    urdf.write_text(
        '<robot name="r">\n  <link name="a"/>\n  <link name="b">\n    <inertial><mass value="1"/>'
        '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>\n  </link>\n'
        '  <joint name="j" type="continuous">\n    <parent link="a"/>\n    <child link="b"/>\n'
        '    <axsi xyz="0 1 0"/>\n  </joint>\n</robot>\n'
    )
    with pytest.warns(UserWarning, match=r"axis\.urdf:9: .*axsi"):
        kanegen.Robot(str(urdf))
    with pytest.raises(kanegen.KanegenError, match=r"axis\.urdf:9"):
        kanegen.Robot(str(urdf), strict=True)


def test_unknown_lock_joint_and_bad_lock_value():
    path = str(ROOT / "robots" / "ur10.toml")
    with pytest.raises(kanegen.KanegenError, match=r"nosuchjoint"):
        kanegen.Robot(path, lock={"nosuchjoint": 0.0})
    with pytest.raises(kanegen.KanegenError):
        kanegen.Robot(path, lock={"elbow": "notanumber"})


def test_snapped_angles(recwarn):
    """The Panda URDF's ROS decimals are snapped (a note each) unless exact_angles; the
    models agree to rounding; a bad tolerance is refused."""
    import warnings
    path = str(pathlib.Path(__file__).parent / "data" / "panda.urdf")
    lock = {"panda_finger_joint1": 0.02, "panda_finger_joint2": 0.02}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        snapped = kanegen.Robot(path, tip="panda_hand", lock=lock)
    notes = [w for w in caught if issubclass(w.category, kanegen.KanegenNote)]
    assert any("panda.urdf:" in str(w.message) and "snapped" in str(w.message) for w in notes)
    exact = kanegen.Robot(path, tip="panda_hand", lock=lock, exact_angles=True)
    q = np.linspace(-1, 1, 7)
    assert np.abs(snapped.mass_matrix(q) - exact.mass_matrix(q)).max() < 1e-9
    with pytest.raises(kanegen.KanegenError, match=r"snap"):
        kanegen.Robot(path, tip="panda_hand", lock=lock, snap_angles=-1.0)


def test_out_writes_the_result_in_place(pair):
    """`out=`: the result written into the caller's array, which is returned, with the bits
    of the call without it, for one state and a batch, on both engines; one state may write
    over its own argument (it is computed first)."""
    for robot in pair[:2]:
        rng = np.random.default_rng(3)
        n = robot.dof
        for shape in ((), (5,), (2 * 2048 + 3,)):
            q, qd, qdd = (rng.uniform(-1, 1, shape + (n,)) for _ in range(3))
            for name, args in (("torques", (q, qd, qdd)), ("mass_matrix", (q,)), ("jacobian", (q,)),
                               ("forward_kinematics", (q,))):
                want = getattr(robot, name)(*args)
                out = np.full(want.shape, np.nan)
                got = getattr(robot, name)(*args, out=out)
                assert got is out, name
                assert np.array_equal(out, want), f"{robot.engine} {name} {shape}"
        q = rng.uniform(-1, 1, n)
        want = robot.gravity(q)
        assert np.array_equal(robot.gravity(q, out=q), want) and np.array_equal(q, want)


def test_out_refuses_what_it_cannot_write(ur10):
    q = np.zeros((3, 6))
    cases = [
        (lambda: ur10.torques(q, q, q, out=np.zeros((3, 6), np.float32)), TypeError, "float64"),
        (lambda: ur10.torques(q, q, q, out=[0.0] * 18), TypeError, "float64"),
        (lambda: ur10.torques(q, q, q, out=np.zeros((3, 7))), ValueError, "expected (3, 6)"),
        (lambda: ur10.torques(q[0], q[0], q[0], out=np.zeros((1, 6))), ValueError, "expected (6,)"),
        (lambda: ur10.mass_matrix(q, out=np.zeros((3, 6, 6), order="F")), ValueError, "C-contiguous"),
        (lambda: ur10.torques(q, q, q, out=np.zeros((3, 12))[:, ::2]), ValueError, "C-contiguous"),
        (lambda: ur10.torques_derivatives(q, q, q, out=np.zeros((3, 6))), TypeError, "returns a tuple"),
        (lambda: ur10.task_space_terms(q, q, out=np.zeros((3, 6))), TypeError, "one array"),
        (lambda: ur10.gravity(q, out=q), ValueError, "share no memory"),
    ]
    readonly = np.zeros((3, 6))
    readonly.flags.writeable = False
    cases.append((lambda: ur10.torques(q, q, q, out=readonly), ValueError, "writeable"))
    for call, error, words in cases:
        with pytest.raises(error) as e:
            call()
        assert words in str(e.value), str(e.value)
