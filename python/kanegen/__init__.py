"""kanegen: a robot's kinematics and dynamics from its URDF or TOML file.

>>> import kanegen, numpy as np
>>> robot = kanegen.Robot.ur10()
>>> robot.torques(np.zeros(6), np.zeros(6), np.zeros(6)).shape
(6,)

Every function of the generator is a method of `Robot`, under its Rust
name (`robot.functions` lists them), taking `(N,)` arrays for one state or
`(B, N)` for a batch. `Robot(..., compile=True)` or `robot.compile()`
computes with the robot's generated C, compiled once and cached.
"""

from ._kanegen import (
    IK_STATUS,
    Identification,
    KanegenError,
    KanegenNote,
    Robot,
    function_table,
    generate,
    identify,
    set_threads,
    threads,
)

__all__ = ["Robot", "Identification", "KanegenError", "KanegenNote", "IK_STATUS", "generate", "identify", "function_table", "set_threads", "threads"]
