"""The two engines agree; a batch is its single calls bit for bit; the compiled library is
cached (a warm start does not compile, a stale library is never loaded); without a compiler
the package says so once and stays on the reference."""

import os
import shutil
import subprocess
import sys
import warnings

import numpy as np
import kanegen
from conftest import ROBOTS, assert_close, load, states

B = 5


def arguments(robot, name, count):
    """`count` states of every argument of `name`, by the table's argument names."""
    _, methods = kanegen.function_table()
    names = dict(methods)[name]
    q, qd, qdd = states(robot, count, seed=11)
    rng = np.random.default_rng(5)
    values = {
        "q": q,
        "qd": qd,
        "qdd": qdd,
        "tau": rng.uniform(-5, 5, (count, robot.dof)),
        "payload": np.column_stack([rng.uniform(0.5, 2, count), rng.uniform(-0.01, 0.01, (count, 3)),
                                    rng.uniform(1e-3, 2e-3, (count, 6)) * [1, 0, 0, 1, 0, 1]]),
        "pi": np.tile(robot.parameters, (count, 1)) * rng.uniform(0.9, 1.1, (count, 10 * robot.dof)),
        "pose": np.stack([robot.forward_kinematics(x) for x in q]),
        "lambda_": rng.uniform(0.01, 0.1, count),
    }
    return [values[a] for a in names]


def parts(result):
    """A result's arrays, in order, whatever its kind."""
    if isinstance(result, tuple):
        return [np.asarray(r) for r in result]
    if hasattr(result, "__dict__"):
        return [np.asarray(v) for v in vars(result).values()]
    return [np.asarray(result)]


TASK_SPACE = {"task_space_inertia", "task_space_inertia_damped", "task_space_terms", "manipulability"}


def test_engines_agree(pair):
    """Every function, compiled against reference, at 50 states: 1e-12 relative to max(1, |x|).
    The task-space functions invert A = J M⁻¹ Jᵀ (+ λ² I), whose rounding grows with its
    condition number κ (docs/task-space.md): for them the bound is max(1e-12, 1e-14 κ)
    (measured worst: 1.8e-15 κ, the tree's damped Λ; 5e-17 κ on the UR10 and the Panda)."""
    ref, fast, _ = pair
    assert ref.functions == fast.functions
    for name in ref.functions:
        args = arguments(ref, name, 50)
        tol = np.full(50, 1e-12)
        if name in TASK_SPACE:
            lam = args[1] if name == "task_space_inertia_damped" else np.zeros(50)
            for k, (q, l) in enumerate(zip(args[0], lam)):
                J = ref.jacobian(q)
                kappa = np.linalg.cond(J @ ref.mass_matrix_inverse(q) @ J.T + l * l * np.eye(6))
                tol[k] = max(1e-12, 1e-14 * kappa)
        for a, b in zip(parts(getattr(ref, name)(*args)), parts(getattr(fast, name)(*args))):
            if a.dtype == bool or a.dtype == np.uint8:
                assert np.array_equal(a, b), name
                continue
            for k in range(50):
                assert_close(b[k], a[k], tol[k], f"{ref.name} {name} state {k}")


def test_batch_is_its_single_calls(pair):
    """Bit for bit, on both engines: a batch of B states and B single calls."""
    for robot in pair[:2]:
        for name in robot.functions:
            args = arguments(robot, name, B)
            batch = parts(getattr(robot, name)(*args))
            for k in range(B):
                single = parts(getattr(robot, name)(*[a[k] for a in args]))
                for x, y in zip(batch, single):
                    assert np.array_equal(x[k], y), f"{robot.engine} {name} state {k}"


def test_threads_do_not_change_a_batch(pair):
    """A batch large enough for several threads (3 × 2,048 + 5 states, blocks of unequal
    length) gives the same bits on 1, 2 and 3 threads, on both engines; `set_threads`
    refuses n < 1; `set_threads(None)` restores one per core."""
    count = 3 * 2048 + 5
    default = kanegen.threads()
    try:
        for robot in pair[:2]:
            for name in ("torques", "mass_matrix", "forward_dynamics_derivatives"):
                args = arguments(robot, name, count)
                results = []
                for n in (1, 2, 3):
                    kanegen.set_threads(n)
                    assert kanegen.threads() == n
                    results.append(parts(getattr(robot, name)(*args)))
                for other in results[1:]:
                    for x, y in zip(results[0], other):
                        assert np.array_equal(x, y), f"{robot.engine} {name}"
                # And each state is its single call.
                for k in (0, 2048, count - 1):
                    single = parts(getattr(robot, name)(*[a[k] for a in args]))
                    for x, y in zip(results[2], single):
                        assert np.array_equal(x[k], y), f"{robot.engine} {name} state {k}"
    finally:
        kanegen.set_threads(None)
    assert kanegen.threads() == default >= 1
    for bad in (0, -1):
        try:
            kanegen.set_threads(bad)
        except ValueError as e:
            assert "set_threads" in str(e) and str(bad) in str(e)
        else:
            raise AssertionError(f"set_threads({bad}) was accepted")


def test_warm_start_does_not_compile(pair):
    _, fast, name = pair
    again = load(name, compile=True)
    assert again.engine_info["compiled"] is False
    assert again.engine_info["library"] == fast.engine_info["library"]


def test_stale_library_is_not_loaded(tmp_path):
    """A library file that is not what its name says (here another robot's) is compiled again."""
    env = dict(os.environ, KANEGEN_CACHE_DIR=str(tmp_path))
    script = (
        "import kanegen, json, sys\n"
        "r = kanegen.Robot(sys.argv[1], compile=True)\n"
        "print(json.dumps(r.engine_info))\n"
    )
    run = lambda robot: subprocess.run([sys.executable, "-c", script, robot], env=env, capture_output=True,  # noqa: E731
                                       text=True, check=True).stdout
    import json
    other = json.loads(run(str(ROBOTS["ur10"][0]).replace("ur10.toml", "friction_arm.toml")))
    gantry = str(ROBOTS["ur10"][0]).replace("ur10.toml", "gantry.toml")
    first = json.loads(run(gantry))
    assert first["compiled"] is True
    shutil.copyfile(other["library"], first["library"])  # the wrong library under the right name
    second = json.loads(run(gantry))
    assert second["compiled"] is True and second["library"] == first["library"]
    third = json.loads(run(gantry))
    assert third["compiled"] is False


def test_no_compiler_stays_on_reference(tmp_path):
    script = (
        "import warnings, kanegen, sys\n"
        "with warnings.catch_warnings(record=True) as w:\n"
        "    warnings.simplefilter('always')\n"
        "    a = kanegen.Robot(sys.argv[1], compile=True)\n"
        "    b = kanegen.Robot(sys.argv[1]); b.compile()\n"
        "said = [str(x.message) for x in w if 'compiler' in str(x.message)]\n"
        "print(a.engine, b.engine, len(said)); print(said[0])\n"
    )
    env = dict(os.environ, KANEGEN_CACHE_DIR=str(tmp_path), CC="/nonexistent/cc")
    out = subprocess.run([sys.executable, "-c", script, ROBOTS["ur10"][0]], env=env, capture_output=True, text=True,
                         check=True).stdout.splitlines()
    assert out[0] == "reference reference 1"
    assert "no C compiler found" in out[1] and "/nonexistent/cc" in out[1]


def test_batch_releases_the_gil():
    """A batch on the reference engine in a thread: the main thread keeps running meanwhile
    (its longest pause is far shorter than the batch)."""
    import threading
    import time
    robot = load("ur10")
    q, qd, qdd = states(robot, 20000)
    done = {}

    def work():
        start = time.perf_counter()
        robot.torques_derivatives(q, qd, qdd)
        done["seconds"] = time.perf_counter() - start

    t = threading.Thread(target=work)
    last, longest = time.perf_counter(), 0.0
    t.start()
    while t.is_alive():
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    t.join()
    assert done["seconds"] > 0.1, done
    assert longest < 0.5 * done["seconds"], (longest, done)
