#!/usr/bin/env bash
# The speed targets side by side: ROUNDS rounds, each Pinocchio's baseline
# (-O3) build and then kanegen's criterion benches of the same functions,
# one after the other on the same machine; prints each round's ratios and
# their median. The machines here are noisy, so a ratio from one round is
# a sample, not a result. The task-space targets (issue 22): task_space_terms
# 5x route A's full set, task_space_inertia 8x the fastest Lambda route of
# task_space.hpp.
#
#   benches/pinocchio/run.sh               # once: install and build Pinocchio's benchmark
#   benches/pinocchio/targets.sh           # 3 rounds, about 40 s each
#   ROUNDS=5 benches/pinocchio/targets.sh
#
# Environment: ROUNDS (3), REPEATS (11), ITERS (100000), BUILD_DIR
# (benches/pinocchio/build), PYTHON (python3), CPU=n to pin both to core n
# with taskset. A failed run prints the end of its log and keeps the logs.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$here/build}"
ROUNDS="${ROUNDS:-3}"
REPEATS="${REPEATS:-11}"
ITERS="${ITERS:-100000}"
PYTHON="${PYTHON:-python3}"
exe="$BUILD_DIR/ur10_baseline"
[[ -x "$exe" ]] || { echo "no $exe: run benches/pinocchio/run.sh first" >&2; exit 1; }
[[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS must be a positive integer, not '$ROUNDS'" >&2; exit 1; }
pin=()
[[ -n "${CPU:-}" ]] && pin=(taskset -c "$CPU")

out="$(mktemp -d)"
# Runs "$@" with its output in the log $1; on failure, shows the log's end.
logged() {
  local log="$1"; shift
  if ! "$@" > "$log" 2>&1; then
    echo "failed: $* (log: $log)" >&2
    tail -20 "$log" >&2
    exit 1
  fi
}
filter='ur10/((forward_kinematics|torques|mass_matrix|forward_dynamics)/(generated|x4)|torques/x8|task_space_(terms|inertia)/generated)$'
(cd "$repo" && logged "$out/build" cargo bench --bench dynamics --no-run)
for r in $(seq 1 "$ROUNDS"); do
  echo "== round $r of $ROUNDS: Pinocchio ($REPEATS x $ITERS calls), then kanegen (criterion) at $(date -u +%H:%M:%S) UTC" >&2
  logged "$out/pinocchio.$r" env OMP_NUM_THREADS=1 "${pin[@]}" "$exe" "$repo/robots/ur10.urdf" "$REPEATS" "$ITERS"
  (cd "$repo" && logged "$out/kanegen.$r" "${pin[@]}" cargo bench --bench dynamics -- "$filter")
done
echo "load average after the runs:$(uptime | sed 's/.*load average://')" >&2

"$PYTHON" - "$out" "$ROUNDS" <<'EOF' || { echo "the logs are in $out" >&2; exit 1; }
import re, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
# Pinocchio's routes to the task-space inertia Lambda (task_space.hpp); the
# inertia target is against the fastest of them in each round.
LAMBDA_ROUTES = (
    "task space A: computeMinverse + computeFrameJacobian + J M^-1 J^T + LLT -> Lambda",
    "task space B: crba(WORLD) + calc + ConstraintCholesky compute + getOSIM -> Lambda",
    "task space B: as above, compute(.., false, false): factor only -> Lambda",
    "task space C: computeDelassusMatrix + LLT + rotate to LWA -> Lambda",
)
TERMS_ROUTE = "task space A full set: Lambda, Jbar, P, bias, gravity (+ nle, g, classical acc)"
# (kanegen bench, states per call, Pinocchio call or calls (the fastest
# counts), target ratio or None, optional: the bench may be missing)
targets = [
    ("ur10/torques/generated", 1, "rnea", 10, False),
    ("ur10/mass_matrix/generated", 1, "crba + symmetrise", 7, False),
    ("ur10/forward_dynamics/generated", 1, "aba (default Convention::LOCAL)", 10, False),
    ("ur10/forward_kinematics/generated", 1, "forwardKinematics(q) + updateFramePlacement(tool0)", 6, False),
    ("ur10/torques/x4", 4, "rnea", 30, False),
    # Issue 24: the f32 batch, eight states a call (no target; f32 against
    # Pinocchio's f64).
    ("ur10/torques/x8", 8, "rnea", None, True),
    # Issue 22.
    ("ur10/task_space_terms/generated", 1, TERMS_ROUTE, 5, False),
    ("ur10/task_space_inertia/generated", 1, LAMBDA_ROUTES, 8, False),
]
def label(call):
    return "fastest Lambda route" if isinstance(call, tuple) else call
units = {"ps": 1e-3, "ns": 1.0, "µs": 1e3, "us": 1e3, "ms": 1e6, "s": 1e9}
ratios = {t[0]: [] for t in targets}
for r in range(1, rounds + 1):
    pin = {}
    for line in open(f"{out}/pinocchio.{r}", encoding="utf-8"):
        f = line.rstrip("\n").split("\t")
        if f[0] == "BENCH":
            pin[f[1]] = float(f[2])
    text = open(f"{out}/kanegen.{r}", encoding="utf-8").read()
    kg = {}
    for m in re.finditer(r"(ur10/\S+)\s+time:\s+\[\S+ \S+ (\S+) (\S+)", text):
        kg[m.group(1)] = float(m.group(2)) * units[m.group(3)]
    print(f"round {r}:")
    for bench, states, call, target, optional in targets:
        calls = call if isinstance(call, tuple) else (call,)
        missing = [c for c in calls if c not in pin]
        if missing:
            sys.exit(f"round {r}: no time for {missing[0]!r} in Pinocchio's output (rebuild: run.sh)")
        if bench not in kg:
            if optional:
                continue
            sys.exit(f"round {r}: no time for {bench} in criterion's output")
        fastest = min(calls, key=lambda c: pin[c])
        k, p = kg[bench] / states, pin[fastest]
        ratios[bench].append(p / k)
        print(f"  {bench:36} {k:8.1f} ns{' per state' if states > 1 else '          '}  {fastest[:24]:24} {p:8.1f} ns  {p / k:5.1f}x")
print()
print(f"| function | target | ratio per round | median | |")
print(f"|---|---|---|---|---|")
for bench, states, call, target, optional in targets:
    rs = ratios[bench]
    goal = f"{target}x" if target else "none,"
    name = bench.split("/")[1] + (f" ({bench.split('/')[2]}, per state)" if states > 1 else "")
    if not rs:
        print(f"| {name} | {goal} {label(call)} | not benchmarked yet: no `{bench}` in benches/dynamics.rs | | |")
        continue
    med = statistics.median(rs)
    verdict = "" if target is None else ("met" if med >= target else "missed")
    print(f"| {name} | {goal} `{label(call).split(' (')[0]}` | {' / '.join(f'{x:.1f}x' for x in rs)} | {med:.1f}x | {verdict} |")
EOF
rm -rf "$out"
