#!/usr/bin/env bash
# Pinocchio (C++) timings for the floating-base quadruped of issue 23:
# robots/solo12.urdf under JointModelFreeFlyer (quadruped.cpp), its four
# feet as 3-D point contacts. ROUNDS rounds, each the -O3 build and then the
# -O3 -march=native build, one after the other; each row's per-round median
# (of REPEATS x ITERS calls), the median and range of those over rounds, and
# the fastest repeat of all rounds (the better estimate at high load).
#
#   benches/pinocchio/quadruped.sh                       # install, build, 5 rounds
#   NO_INSTALL=1 ROUNDS=3 REPEATS=11 benches/pinocchio/quadruped.sh
#   URDF=robots/g1.urdf FEET=left_ankle_roll_link,right_ankle_roll_link benches/pinocchio/quadruped.sh
#
# Environment: as run.sh (PYTHON, PIN_VERSION, BUILD_DIR, CXX, NO_INSTALL,
# CPU=n, PARALLEL=1), plus ROUNDS (5), REPEATS (11), ITERS (20000), URDF
# (robots/solo12.urdf), FEET (FL_FOOT,FR_FOOT,HL_FOOT,HR_FOOT), KANEGEN (1:
# also generate kanegen's contact_dynamics for URDF and FEET as C with
# `cargo run --release -p kanegen -- generate --lang c --prefix kg`, compile
# it with each build's flags by CC (gcc), check it against forwardDynamics
# and time it in the same binary; 0: Pinocchio only). Exits 1 if
# Pinocchio's own checks (aba after rnea, the contact constraint, the two
# contact routes) or kanegen's are off by more than 1e-9.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROUNDS="${ROUNDS:-5}"
REPEATS="${REPEATS:-11}"
ITERS="${ITERS:-20000}"
FEET="${FEET:-FL_FOOT,FR_FOOT,HL_FOOT,HR_FOOT}"
# shellcheck source=env.sh
source "$here/env.sh"
URDF="${URDF:-$repo/robots/solo12.urdf}"
[[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS must be a positive integer, not '$ROUNDS'" >&2; exit 1; }

declare -A FLAGS=([baseline]="-O3" [native]="-O3 -march=native")
kdir="$BUILD_DIR/kanegen_contacts"
if [[ "${KANEGEN:-1}" == 1 ]]; then
  echo "generating kanegen's contact_dynamics (C) for ${URDF#"$repo"/}, contacts $FEET ..." >&2
  (cd "$repo" && cargo run --release -q -p kanegen -- generate "$URDF" --floating-base --tip "${FEET%%,*}" \
    --contacts "$FEET" --functions contact_dynamics --lang c --prefix kg --out "$kdir")
fi
pids=()
for v in baseline native; do
  exe="$BUILD_DIR/quadruped_$v"
  kg=()
  if [[ "${KANEGEN:-1}" == 1 ]]; then
    # shellcheck disable=SC2086
    "${CC:-gcc}" -std=c99 ${FLAGS[$v]} -c "$kdir/kg.c" -I"$kdir" -o "$BUILD_DIR/kg_$v.o"
    kg=(-DKANEGEN_CONTACTS -I"$kdir" "$BUILD_DIR/kg_$v.o")
  fi
  # shellcheck disable=SC2206
  cmd=("$CXX" ${FLAGS[$v]} -fvisibility=hidden -fvisibility-inlines-hidden "${COMMON[@]}"
    "$here/quadruped.cpp" "${kg[@]}" -o "$exe" -L"$BUILD_DIR" -Wl,-rpath,"$BUILD_DIR" -lur10loader
    "${RPATH[@]}" -lboost_serialization)
  if stale "$exe" "${cmd[*]}" "$here/quadruped.cpp" "$here/bench.hpp" "${kg[@]:2}"; then
    echo "building quadruped_$v (${FLAGS[$v]}) ... (several minutes: Pinocchio is heavy to compile)" >&2
    if [[ "${PARALLEL:-0}" == 1 ]]; then
      ( "${cmd[@]}" && echo "${cmd[*]}" > "$exe.cmd" ) &
      pids+=("$!")
    else
      "${cmd[@]}"
      echo "${cmd[*]}" > "$exe.cmd"
    fi
  fi
done
for p in "${pids[@]}"; do wait "$p"; done

pin=()
[[ -n "${CPU:-}" ]] && pin=(taskset -c "$CPU")
out="$BUILD_DIR/quadruped"
mkdir -p "$out"
rm -f "$out"/*.out
for r in $(seq 1 "$ROUNDS"); do
  for v in baseline native; do
    echo "== round $r of $ROUNDS: quadruped_$v (${FLAGS[$v]}), $REPEATS x $ITERS calls, $(date -u +%H:%M:%S) UTC" >&2
    OMP_NUM_THREADS=1 "${pin[@]}" "$BUILD_DIR/quadruped_$v" "$URDF" "$REPEATS" "$ITERS" "$FEET" > "$out/$v.$r.out"
  done
done
grep -v $'^BENCH\t' "$out/native.1.out" >&2

echo
echo "Pinocchio $pin_ver (pip pin==$PIN_VERSION), $("$CXX" --version | head -1)"
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores visible; load average after the runs:$(uptime | sed 's/.*load average://')"
echo "robot: ${URDF#"$repo"/} under JointModelFreeFlyer, contacts $FEET"
echo "ns per call: median over $ROUNDS rounds of each round's median of $REPEATS x $ITERS calls [range of the round medians] (fastest repeat of all)"
echo
"$PYTHON" - "$out" "$ROUNDS" <<'PY'
import re, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
rows, bad = {}, []
for v in ("baseline", "native"):
    for r in range(1, rounds + 1):
        for line in open(f"{out}/{v}.{r}.out"):
            if line.startswith("BENCH\t"):
                _, name, med, fastest = line.rstrip("\n").split("\t")
                rows.setdefault(name, {}).setdefault(v, []).append((float(med), float(fastest)))
            m = re.match(r"check (.*) = ([-+0-9.e]+)", line)
            if m and float(m.group(2)) > 1e-9:
                bad.append(f"{v}.{r}: {line.strip()}")
def cell(runs):
    meds = [m for m, _ in runs]
    return f"{statistics.median(meds):.0f} [{min(meds):.0f}-{max(meds):.0f}] ({min(f for _, f in runs):.0f})"
print(f"| {'call':<84} | {'-O3':>26} | {'-O3 -march=native':>26} |")
print(f"|{'-' * 86}|{'-' * 27}:|{'-' * 27}:|")
for name, by in rows.items():
    print(f"| {name:<84} | {cell(by['baseline']):>26} | {cell(by['native']):>26} |")
for b in bad:
    print("check failed:", b, file=sys.stderr)
sys.exit(1 if bad else 0)
PY
