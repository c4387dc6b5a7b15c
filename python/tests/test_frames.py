"""The frame functions (`frames=[...]`, docs/frames.md): shapes, each frame equal to the tip
functions of the same robot with `tip` at that frame, on both engines, and the errors."""

import numpy as np
import pytest

import kanegen
from conftest import ROOT, assert_close, states

HAND = str(ROOT / "robots" / "two_finger_hand.toml")
FRAMES = ["left_tip", "right_tip", "palm"]


@pytest.fixture(scope="module")
def framed():
    return kanegen.Robot(HAND, tip="left_tip", frames=FRAMES), kanegen.Robot(
        HAND, tip="left_tip", frames=FRAMES, compile=True
    )


def test_each_frame_is_the_tip_of_its_own_robot(framed):
    reference, compiled = framed
    assert compiled.engine == "compiled", compiled.engine_info
    q, qd, _ = states(reference, 20, seed=3)
    n = reference.dof
    for robot in framed:
        placements, jacobians, dot_v = (
            robot.frame_placements(q),
            robot.frame_jacobians(q),
            robot.frame_jacobians_dot_v(q, qd),
        )
        assert placements.shape == (20, 3, 4, 4) and jacobians.shape == (20, 3, 6, n) and dot_v.shape == (20, 3, 6)
        assert robot.frame_placements(q[0]).shape == (3, 4, 4)
        for k, name in enumerate(FRAMES):
            tip = kanegen.Robot(HAND, tip=name)
            assert_close(placements[:, k], tip.forward_kinematics(q), 1e-12, f"{name} placement")
            assert_close(jacobians[:, k], tip.jacobian(q), 1e-12, f"{name} jacobian")
            assert_close(dot_v[:, k], tip.jacobian_dot_qd(q, qd), 1e-12, f"{name} J̇q̇")
    assert_close(compiled.frame_jacobians(q), reference.frame_jacobians(q), 1e-12, "compiled vs reference")


def test_frames_are_asked_for_and_checked():
    with pytest.raises(AttributeError, match="without frames"):
        kanegen.Robot(HAND, tip="left_tip").frame_placements(np.zeros(5))
    with pytest.raises(kanegen.KanegenError, match="link `nowhere`: cannot be a frame"):
        kanegen.Robot(HAND, tip="left_tip", frames=["left_tip", "nowhere"])
