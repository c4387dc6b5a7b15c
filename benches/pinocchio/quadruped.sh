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
# also kanegen's side, below; 0: Pinocchio only), FMA (1: kanegen's native
# Rust generated with --fma, fused multiply-adds as g++ -march=native makes). Exits 1 if Pinocchio's own
# checks (aba after rnea, the contact constraint, the two contact routes),
# kanegen's contact_dynamics against forwardDynamics, or kanegen's
# h_G = A_G v and centre of mass against Pinocchio's at the state, are off by
# more than 1e-9.
#
# kanegen's side: contact_dynamics for URDF and FEET generated as C with
# `cargo run --release -p kanegen -- generate --lang c --prefix kg`, compiled
# with each build's flags by CC (gcc) into the same binary as Pinocchio; and
# the centroidal rows generated as Rust and compiled into quadruped_kanegen.rs
# by rustc -O (beside the -O3 build) and rustc -O -C target-cpu=native
# (beside the native one), run right after Pinocchio in each round; the table
# gets its "kanegen ..." rows and the ratios.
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
    --contacts "$FEET" --functions contact_dynamics --lang c --prefix kg --out "$kdir.new")
  # Replaced only when the generated files change, so that an unchanged kg.c rebuilds nothing
  # (the two Pinocchio builds take minutes).
  mkdir -p "$kdir"
  for f in kg.c kg.h; do
    cmp -s "$kdir.new/$f" "$kdir/$f" || mv "$kdir.new/$f" "$kdir/$f"
  done
  rm -rf "$kdir.new"
fi
pids=()
for v in baseline native; do
  exe="$BUILD_DIR/quadruped_$v"
  kg=()
  if [[ "${KANEGEN:-1}" == 1 ]]; then
    obj="$BUILD_DIR/kg_$v.o"
    # shellcheck disable=SC2206
    ccmd=("${CC:-gcc}" -std=c99 ${FLAGS[$v]} -c "$kdir/kg.c" -I"$kdir" -o "$obj")
    if stale "$obj" "${ccmd[*]}" "$kdir/kg.c" "$kdir/kg.h"; then
      "${ccmd[@]}"
      echo "${ccmd[*]}" > "$obj.cmd"
    fi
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

KANEGEN="${KANEGEN:-1}"
declare -A RFLAGS=([baseline]="-O" [native]="-O -C target-cpu=native")
if [[ "$KANEGEN" == 1 ]]; then
  (cd "$repo" && cargo build --release --quiet --bin kanegen)
  # Generates the Rust rows into $1, with the further options "${@:2}".
  generate_rows() {
    "$repo/target/release/kanegen" generate "$URDF" --floating-base --tip "${FEET%%,*}" "${@:2}" \
      --functions torques,mass_matrix,forward_dynamics,torques_derivatives,forward_dynamics_derivatives,center_of_mass,center_of_mass_jacobian,centroidal_momentum_matrix,centroidal_momentum_matrix_dot_v \
      --out "$1" 2>&1 | grep -v '^warning:' >&2
  }
  declare -A GEN=([baseline]="$BUILD_DIR/quadruped_floating.rs" [native]="$BUILD_DIR/quadruped_floating.rs")
  generate_rows "${GEN[baseline]}"
  # FMA=1: the native side generated with --fma as well, since g++ contracts a*b + c into FMAs
  # at -O3 -march=native (C++ defaults to -ffp-contract=fast) and rustc never does.
  if [[ "${FMA:-0}" == 1 ]]; then
    GEN[native]="$BUILD_DIR/quadruped_floating_fma.rs"
    generate_rows "${GEN[native]}" --fma
  fi
  for v in baseline native; do
    # shellcheck disable=SC2086
    KANEGEN_FLOATING_RS="${GEN[$v]}" rustc --edition 2021 ${RFLAGS[$v]} "$here/quadruped_kanegen.rs" \
      -o "$BUILD_DIR/quadruped_kanegen_$v"
  done
fi

pin=()
[[ -n "${CPU:-}" ]] && pin=(taskset -c "$CPU")
out="$BUILD_DIR/quadruped"
mkdir -p "$out"
rm -f "$out"/*.out
for r in $(seq 1 "$ROUNDS"); do
  for v in baseline native; do
    echo "== round $r of $ROUNDS: quadruped_$v (${FLAGS[$v]}), $REPEATS x $ITERS calls, $(date -u +%H:%M:%S) UTC" >&2
    OMP_NUM_THREADS=1 "${pin[@]}" "$BUILD_DIR/quadruped_$v" "$URDF" "$REPEATS" "$ITERS" "$FEET" > "$out/$v.$r.out"
    if [[ "$KANEGEN" == 1 ]]; then
      "${pin[@]}" "$BUILD_DIR/quadruped_kanegen_$v" "$REPEATS" "$ITERS" >> "$out/$v.$r.out"
    fi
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
def values(line):
    return [float(x) for x in line.split("[", 1)[1].rstrip("]\n").split(",")]
for v in ("baseline", "native"):
    for r in range(1, rounds + 1):
        printed = {}
        for line in open(f"{out}/{v}.{r}.out"):
            if line.startswith("BENCH\t"):
                _, name, med, fastest = line.rstrip("\n").split("\t")
                rows.setdefault(name, {}).setdefault(v, []).append((float(med), float(fastest)))
            m = re.match(r"check (.*) = ([-+0-9.e]+)", line)
            if m and float(m.group(2)) > 1e-9:
                bad.append(f"{v}.{r}: {line.strip()}")
            for key in ("h_G = A_G v", "com", "rnea(q,v,a)", "aba(q,v,tau)"):
                for who in ("", "kanegen "):
                    if line.startswith(who + key + " "):
                        printed[who + key] = values(line)
        # kanegen's values at the state against Pinocchio's (relative to the largest entry, or 1).
        for key in ("h_G = A_G v", "com", "rnea(q,v,a)", "aba(q,v,tau)"):
            if "kanegen " + key in printed:
                a, b = printed["kanegen " + key], printed[key]
                err = max(abs(x - y) for x, y in zip(a, b)) / max([1.0] + [abs(y) for y in b])
                if v == "native" and r == 1:
                    print(f"check kanegen {key} against Pinocchio at the state = {err:.1e}", file=sys.stderr)
                if err > 1e-9 or len(a) != len(b):
                    bad.append(f"{v}.{r}: kanegen {key} differs from Pinocchio's by {err:e}")
def cell(runs):
    meds = [m for m, _ in runs]
    return f"{statistics.median(meds):.0f} [{min(meds):.0f}-{max(meds):.0f}] ({min(f for _, f in runs):.0f})"
print(f"| {'call':<84} | {'-O3':>26} | {'-O3 -march=native':>26} |")
print(f"|{'-' * 86}|{'-' * 27}:|{'-' * 27}:|")
for name, by in rows.items():
    print(f"| {name:<84} | {cell(by['baseline']):>26} | {cell(by['native']):>26} |")
# Pinocchio's time over kanegen's, per build: of the round medians' medians (of the fastest repeats).
pairs = [("rnea", "kanegen torques"),
         ("crba + symmetrise", "kanegen mass_matrix"),
         ("aba (default Convention::LOCAL)", "kanegen forward_dynamics"),
         ("computeRNEADerivatives", "kanegen torques_derivatives"),
         ("computeABADerivatives", "kanegen forward_dynamics_derivatives"),
         ("centerOfMass(q)", "kanegen center_of_mass"),
         ("jacobianCenterOfMass(q)", "kanegen center_of_mass_jacobian"),
         ("ccrba(q, v): A_G and h_G", "kanegen centroidal_momentum_matrix + A_G v"),
         ("dccrba(q, v): dA_G (and A_G)", "kanegen centroidal_momentum_matrix_dot_v"),
         ("contact dynamics, stacked: J_c, gamma + forwardDynamics(q, v, tau, J_c, gamma)",
          "kanegen contact_dynamics (generated C, same flags)")]
if any(k in rows for _, k in pairs):
    print()
    print("| Pinocchio / kanegen | -O3 / -O | -O3 -march=native / -O -C target-cpu=native |")
    print("|---|---:|---:|")
for p, k in pairs:
    if p in rows and k in rows:
        def ratio(v):
            med = statistics.median(m for m, _ in rows[p][v]) / statistics.median(m for m, _ in rows[k][v])
            fast = min(f for _, f in rows[p][v]) / min(f for _, f in rows[k][v])
            return f"{med:.1f}x ({fast:.1f}x)"
        print(f"| {p} / {k[len('kanegen '):]} | {ratio('baseline')} | {ratio('native')} |")
for b in bad:
    print("check failed:", b, file=sys.stderr)
sys.exit(1 if bad else 0)
PY
