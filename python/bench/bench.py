"""Side by side: kanegen's Python package and Pinocchio's Python bindings on
the UR10 (robots/ur10.urdf for both), per call. The machines here drift by
tens of percent within a minute, so each figure is measured in ROUNDS
rounds that alternate the two (each the best of 3 loops of CALLS calls),
and the table gives the medians and each ratio's median and range.

    pip install pin==4.1.0        # Pinocchio 4.1's Python bindings
    python python/bench/bench.py  # from the repository root

Prints one table (µs per call or per state, and the ratios), and the
compile step's time for the UR10 and the Panda in a fresh cache.
"""

import os
import sys
import tempfile
import time

import numpy as np

import kanegen

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
URDF = os.path.join(ROOT, "robots", "ur10.urdf")
LOOPS, CALLS, BATCH = 3, int(os.environ.get("CALLS", 20000)), int(os.environ.get("BATCH", 100000))
ROUNDS = int(os.environ.get("ROUNDS", 5))


def best(f, *args, n=CALLS):
    """Best of LOOPS loops of n calls, µs per call."""
    out = []
    for _ in range(LOOPS):
        start = time.perf_counter()
        for _ in range(n):
            f(*args)
        out.append((time.perf_counter() - start) / n * 1e6)
    return min(out)


def best_once(f, *args, loops=LOOPS):
    out = []
    for _ in range(loops):
        start = time.perf_counter()
        f(*args)
        out.append(time.perf_counter() - start)
    return min(out)


def main():
    rng = np.random.default_rng(1)
    q, qd, qdd = (rng.uniform(-1, 1, 6) for _ in range(3))
    cache = tempfile.mkdtemp(prefix="kanegen-bench-")
    os.environ["KANEGEN_CACHE_DIR"] = cache
    compile_times = {}
    for name, path in [("ur10", URDF), ("panda", os.path.join(ROOT, "robots", "panda.toml"))]:
        start = time.perf_counter()
        kanegen.Robot(path, compile=True)
        cold = time.perf_counter() - start
        start = time.perf_counter()
        warm = kanegen.Robot(path, compile=True)
        compile_times[name] = (cold, time.perf_counter() - start, warm.engine_info["compiled"])
    ref = kanegen.Robot(URDF)
    fast = kanegen.Robot(URDF, compile=True)
    rows = []
    try:
        import pinocchio as pin
    except ImportError:
        pin = None
        print("pinocchio not installed (pip install pin==4.1.0): kanegen's figures only", file=sys.stderr)
    if pin is not None:
        model = pin.buildModelFromUrdf(URDF)
        data = model.createData()
        tau = pin.rnea(model, data, q, qd, qdd)
        pin_fns = {
            "torques": ("rnea", lambda: pin.rnea(model, data, q, qd, qdd)),
            "mass_matrix": ("crba", lambda: pin.crba(model, data, q)),
            "forward_dynamics": ("aba", lambda: pin.aba(model, data, q, qd, tau)),
            "torques_derivatives": (
                "computeRNEADerivatives",
                lambda: pin.computeRNEADerivatives(model, data, q, qd, qdd),
            ),
        }
    else:
        tau = fast.torques(q, qd, qdd)
        pin_fns = {}
    args = {"torques": (q, qd, qdd), "mass_matrix": (q,), "forward_dynamics": (q, qd, tau),
            "torques_derivatives": (q, qd, qdd)}
    med = lambda xs: float(np.median(xs))  # noqa: E731
    for name, a in args.items():
        p, r, c = [], [], []
        for _ in range(ROUNDS):
            if name in pin_fns:
                p.append(best(pin_fns[name][1]))
            c.append(best(getattr(fast, name), *a))
            r.append(best(getattr(ref, name), *a, n=CALLS // 4))
        ratios = [x / y for x, y in zip(p, c)] or [float("nan")]
        rows.append((name, pin_fns.get(name, ("-",))[0], med(p) if p else float("nan"), med(r), med(c), ratios))
    print(f"single call, µs: medians of {ROUNDS} alternating rounds, each the best of {LOOPS} loops of {CALLS} calls")
    print("| function | Pinocchio | Pinocchio µs | kanegen reference µs | kanegen compiled µs | compiled / Pinocchio (median, range) |")
    print("|---|---|---|---|---|---|")
    for name, pname, p, r, c, ratios in rows:
        print(f"| `{name}` | `{pname}` | {p:.2f} | {r:.2f} | {c:.3f} | {med(ratios):.2f}× ({min(ratios):.2f}–{max(ratios):.2f}) |")
    # Batches.
    Q, QD, QDD = (rng.uniform(-1, 1, (BATCH, 6)) for _ in range(3))
    small = BATCH // 10
    k_batch, k1_batch, ko_batch, ko1_batch, p_batch, r_batch = [], [], [], [], [], []
    cores = kanegen.threads()
    out = np.empty((BATCH, 6))
    into = lambda: fast.torques(Q, QD, QDD, out=out)  # noqa: E731
    for _ in range(ROUNDS):
        k_batch.append(best_once(fast.torques, Q, QD, QDD) / BATCH * 1e9)
        ko_batch.append(best_once(into) / BATCH * 1e9)
        kanegen.set_threads(1)
        k1_batch.append(best_once(fast.torques, Q, QD, QDD) / BATCH * 1e9)
        ko1_batch.append(best_once(into) / BATCH * 1e9)
        kanegen.set_threads(None)
        r_batch.append(best_once(ref.torques, Q[:small], QD[:small], QDD[:small], loops=1) / small * 1e9)
        if pin is not None:
            def loop():
                for k in range(small):
                    pin.rnea(model, data, Q[k], QD[k], QDD[k])
            p_batch.append(best_once(loop, loops=1) / small * 1e9)
    print(f"\nbatch of {BATCH} states of `torques`, ns per state (medians of {ROUNDS} rounds)")
    print(f"kanegen compiled: {med(k_batch):.1f} ns on {cores} threads, {med(k1_batch):.1f} ns on 1; "
          f"reference: {med(r_batch):.0f} ns on {cores} threads")
    print(f"into an existing array (out=): {med(ko_batch):.1f} ns on {cores} threads, {med(ko1_batch):.1f} ns on 1")
    if p_batch:
        for label, ks in ((f"{cores} threads", k_batch), ("1 thread", k1_batch),
                          (f"{cores} threads, out=", ko_batch), ("1 thread, out=", ko1_batch)):
            ratios = [x / y for x, y in zip(p_batch, ks)]
            print(f"a Python loop of Pinocchio's rnea: {med(p_batch):.0f} ns; compiled on {label}: "
                  f"{med(ratios):.1f}× (range {min(ratios):.1f}–{max(ratios):.1f}×)")
    print("\ncompile step (fresh cache, then a second start)")
    for name, (cold, warm, recompiled) in compile_times.items():
        print(f"{name}: {cold:.1f} s cold, {warm * 1e3:.0f} ms warm (recompiled: {recompiled})")


if __name__ == "__main__":
    main()
