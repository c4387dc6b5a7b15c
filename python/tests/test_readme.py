"""The README's Python example runs as written (from the repository root), and
kanegen.generate returns the module's code."""

import os
import re

import pytest
import kanegen
from conftest import ROOT, load


def test_readme_example_runs(capsys, monkeypatch):
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Python"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    assert 8 <= len(code.strip().splitlines()) <= 12
    monkeypatch.chdir(ROOT)
    exec(compile(code, "README.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert out[-1].startswith("compiled ")
    assert float(out[-1].split()[1]) < 1e-12


def test_generate():
    robot = load("ur10")
    rust = kanegen.generate(robot)
    assert "pub fn torques(" in rust and "pub const DOF: usize = 6;" in rust
    c = kanegen.generate(robot, lang="c", functions=["torques", "gravity"])
    assert "void ur10_torques(const double q[6], const double qd[6], const double qdd[6], double tau[6])" in c
    assert "ur10_mass_matrix" not in c
    assert kanegen.generate(robot) == rust  # deterministic
    fused = kanegen.generate(robot, lang="c", functions=["torques"], fma=True)
    assert "fma(" in fused and "fma(" not in c
    assert "(130 mul + add pairs fused)" in fused
    with pytest.raises(kanegen.KanegenError, match=r"lang `cpp`"):
        kanegen.generate(robot, lang="cpp")
    with pytest.raises(kanegen.KanegenError, match=r"no function `torque`"):
        kanegen.generate(robot, functions=["torque"])


def test_every_table_row_is_a_method():
    table, methods = kanegen.function_table()
    assert dict(table) == dict(methods)
    for name, args in table:
        assert hasattr(kanegen.Robot, name), name
    robot = load("ur10")
    assert set(robot.functions) <= set(dict(table))
    assert robot.dof == 6 and len(robot.joint_names) == 6 and robot.ik_family == "three_parallel"
    assert robot.position_limits.shape == (6, 2) and robot.num_base_parameters == 36
    assert "τ" in robot.doc("torques") or "torques" in robot.doc("torques")
