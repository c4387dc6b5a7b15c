"""kanegen.identify on numpy arrays gives what `kanegen identify` gives on the same data, finds
the model's own base parameters from its own torques, and its result builds a Robot."""

import os
import subprocess

import numpy as np
import pytest
import kanegen
from conftest import ROOT, assert_close

CLI = ROOT / "target" / "release" / "kanegen"
UR10 = str(ROOT / "robots" / "ur10.toml")


def recording(robot, samples=1500, seed=2):
    """A seeded five-harmonic Fourier motion over 15 s and the model's own torques, plus
    viscous and Coulomb friction of (2, 3) N·m·s/rad and N·m on every joint."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 15.0, samples)
    w = 2 * np.pi * 0.1 * np.arange(1, 6)
    a, b = rng.uniform(-0.12, 0.12, (2, robot.dof, 5))
    q = (a[None] * np.sin(w * t[:, None, None]) + b[None] * np.cos(w * t[:, None, None])).sum(-1)
    qd = (a[None] * w * np.cos(w * t[:, None, None]) - b[None] * w * np.sin(w * t[:, None, None])).sum(-1)
    qdd = -(a[None] * w**2 * np.sin(w * t[:, None, None]) + b[None] * w**2 * np.cos(w * t[:, None, None])).sum(-1)
    tau = robot.torques(q, qd, qdd) + 2.0 * qd + 3.0 * np.sign(qd)
    return t, q, qd, qdd, tau


@pytest.fixture(scope="module")
def data():
    robot = kanegen.Robot(UR10)
    return robot, recording(robot)


def test_identify_finds_the_model_and_friction(data):
    robot, (t, q, qd, qdd, tau) = data
    r = kanegen.identify(robot, t, q, tau, friction=True, qd=qd, qdd=qdd)
    assert r.names == robot.base_parameter_names
    assert_close(r.values, robot.base_parameters_of(robot.parameters), 1e-6, "base parameters")
    for joint, (name, viscous, coulomb) in zip(robot.joint_names, r.friction):
        assert name == joint and abs(viscous - 2.0) < 1e-6 and abs(coulomb - 3.0) < 1e-6
    assert r.fit == "consistent" and len(r.bodies) == robot.dof
    assert all(s >= 0 for s in r.sigma_percent)


def test_identify_equals_the_command_line(data, tmp_path):
    assert CLI.exists(), f"{CLI} is built by `cargo build --release` (the README's test command builds it)"
    robot, (t, q, qd, qdd, tau) = data
    r = kanegen.identify(robot, t, q, tau, friction=True)
    csv = tmp_path / "recording.csv"
    n = robot.dof
    header = ["t"] + [f"q{j + 1}" for j in range(n)] + [f"tau{j + 1}" for j in range(n)]
    rows = np.column_stack([t, q, tau])
    csv.write_text(",".join(header) + "\n" + "".join(",".join(repr(float(x)) for x in row) + "\n" for row in rows))
    out = tmp_path / "identified.toml"
    subprocess.run([str(CLI), "identify", UR10, "--data", str(csv), "--friction", "--out", str(out)], check=True,
                   capture_output=True)
    assert out.read_text() == r.toml


def test_identified_file_builds_a_robot(data, tmp_path):
    robot, (t, q, qd, qdd, tau) = data
    r = kanegen.identify(robot, t, q, tau, friction=True, qd=qd, qdd=qdd)
    path = tmp_path / "identified.toml"
    r.save(str(path))
    fitted = kanegen.Robot(UR10, parameters=str(path))
    assert "kane_torques" not in fitted.functions
    # The identified model reproduces the recorded torques (friction included).
    assert_close(fitted.torques(q[::50], qd[::50], qdd[::50]), tau[::50], 1e-5, "identified model")
    with pytest.raises(kanegen.KanegenError, match="identified.toml"):
        kanegen.Robot(UR10, parameters=str(ROOT / "robots" / "ur10.toml"))


def test_identify_refuses_bad_data(data):
    robot, (t, q, qd, qdd, tau) = data
    with pytest.raises(ValueError, match=r"`tau` has shape"):
        kanegen.identify(robot, t, q, tau[:, :3])
    with pytest.raises(kanegen.KanegenError, match="from a file"):
        kanegen.identify(kanegen.Robot.ur10(), t, q, tau)
    bad = q.copy()
    bad[10, 2] = np.nan
    with pytest.raises(kanegen.KanegenError):
        kanegen.identify(robot, t, bad, tau)
