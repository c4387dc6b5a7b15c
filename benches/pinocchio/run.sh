#!/usr/bin/env bash
# Pinocchio (C++) timings for the UR10, next to kanegen's benchmarks.
#
#   benches/pinocchio/run.sh                 # install, build both variants, run, print the table
#   REPEATS=5 ITERS=20000 benches/pinocchio/run.sh   # quicker, noisier
#
# Environment: PYTHON (python3), PIN_VERSION (4.1.0), BUILD_DIR
# (benches/pinocchio/build), REPEATS (21), ITERS (100000), CXX (g++),
# NO_INSTALL=1 to skip pip, CPU=n to pin the runs to core n with taskset,
# PARALLEL=1 to compile the two builds at the same time (twice the memory).
# After the runs it checks the regressor's parameters in kanegen's convention
# (check_params.py) and exits 1 if they do not match robots/ur10.toml.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPEATS="${REPEATS:-21}"
ITERS="${ITERS:-100000}"
# Steps 1-3 (install, paths and flags, the URDF loader): env.sh.
# shellcheck source=env.sh
source "$here/env.sh"
URDF="$repo/robots/ur10.urdf"
declare -A FLAGS=([baseline]="-O3" [native]="-O3 -march=native")
pids=()
for v in baseline native; do
  exe="$BUILD_DIR/ur10_$v"
  # shellcheck disable=SC2206
  cmd=("$CXX" ${FLAGS[$v]} -fvisibility=hidden -fvisibility-inlines-hidden "${COMMON[@]}"
    "$here/ur10.cpp" -o "$exe" -L"$BUILD_DIR" -Wl,-rpath,"$BUILD_DIR" -lur10loader
    "${RPATH[@]}" -lboost_serialization)
  if stale "$exe" "${cmd[*]}" "$here/ur10.cpp" "$here/bench.hpp" "$here/task_space.hpp"; then
    echo "building ur10_$v (${FLAGS[$v]}) ... (4-5 minutes each on 2 idle cores, 35 minutes for both with PARALLEL=1 at load 7: Pinocchio is heavy to compile)" >&2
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

# 4. Run, one build after the other (single-threaded).
pin=()
[[ -n "${CPU:-}" ]] && pin=(taskset -c "$CPU")
for v in baseline native; do
  echo "== ur10_$v (${FLAGS[$v]}): $REPEATS repeats x $ITERS calls" >&2
  OMP_NUM_THREADS=1 "${pin[@]}" "$BUILD_DIR/ur10_$v" "$URDF" "$REPEATS" "$ITERS" | tee "$BUILD_DIR/$v.out" | grep -v -E $'^(BENCH|TS)\t' >&2
done
# 5. The regressor's parameters in kanegen's convention against robots/ur10.toml
# (see check_params.py); a mismatch fails the script after the table.
checks=0
for v in baseline native; do
  "$PYTHON" "$here/check_params.py" "$repo/robots/ur10.toml" "$BUILD_DIR/$v.out" >&2 || checks=1
done
# 6. Task space (issue 22): Pinocchio's routes A, B and C agree (ur10_* prints
# the check), and kanegen's terms match route A: kanegen_check.rs, compiled
# with plain rustc against ur10-generated/snapshot/ur10.rs (not a workspace
# member), which also times kanegen's hand-assembled route in this loop.
for v in baseline native; do
  grep -q '^check task space routes .*: ok$' "$BUILD_DIR/$v.out" ||
    { echo "ur10_$v: Pinocchio's task-space routes disagree (see $BUILD_DIR/$v.out)" >&2; checks=1; }
done
RUSTC="${RUSTC:-rustc}"
rm -f "$BUILD_DIR/kanegen.out"
if command -v "$RUSTC" > /dev/null; then
  snapshot="$repo/ur10-generated/snapshot/ur10.rs"
  cfg=()
  grep -q 'pub fn task_space_terms' "$snapshot" && cfg=(--cfg kanegen_task_space)
  cmd=("$RUSTC" --edition 2021 -C opt-level=3 "${cfg[@]}" "$here/kanegen_check.rs" -o "$BUILD_DIR/kanegen_check")
  if stale "$BUILD_DIR/kanegen_check" "${cmd[*]}" "$here/kanegen_check.rs" "$here/task_space_hand.rs" "$snapshot"; then
    echo "building kanegen_check ..." >&2
    "${cmd[@]}"
    echo "${cmd[*]}" > "$BUILD_DIR/kanegen_check.cmd"
  fi
  for v in baseline native; do
    "$BUILD_DIR/kanegen_check" check "$BUILD_DIR/$v.out" >&2 || checks=1
  done
  "${pin[@]}" "$BUILD_DIR/kanegen_check" time "$REPEATS" "$ITERS" > "$BUILD_DIR/kanegen.out"
else
  echo "no $RUSTC: kanegen's task-space terms not checked against Pinocchio's" >&2
  checks=1
fi

echo
echo "Pinocchio $pin_ver (pip pin==$PIN_VERSION), $("$CXX" --version | head -1)"
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores visible; load average after the runs:$(uptime | sed 's/.*load average://')"
echo "flags: -std=c++17 -DNDEBUG, header-instantiated; baseline = -O3, native = -O3 -march=native"
echo "ns per call, median of $REPEATS repeats x $ITERS calls (min in parentheses)"
echo
join -t $'\t' -j 1 -o 1.2,1.3,1.4,2.3,2.4 \
  <(grep '^BENCH' "$BUILD_DIR/baseline.out" | awk -F'\t' '{printf "%02d\t%s\t%s\t%s\n", NR, $2, $3, $4}') \
  <(grep '^BENCH' "$BUILD_DIR/native.out" | awk -F'\t' '{printf "%02d\t%s\t%s\t%s\n", NR, $2, $3, $4}') |
  awk -F'\t' 'BEGIN { printf "| %-78s | %19s | %19s |\n|%s|%s|%s|\n", "call", "-O3", "-O3 -march=native", \
                      "--------------------------------------------------------------------------------", "---------------------:", "---------------------:" }
              { printf "| %-78s | %8.1f (%8.1f) | %8.1f (%8.1f) |\n", $1, $2, $3, $4, $5 }'
if [[ -f "$BUILD_DIR/kanegen.out" ]]; then
  echo
  echo "kanegen in the same loop (kanegen_check.rs, rustc -C opt-level=3; criterion: cargo bench --bench dynamics -- task_space):"
  awk -F'\t' '/^BENCH/ { printf "| %-78s | %8.1f (%8.1f) |\n", $2, $3, $4 }' "$BUILD_DIR/kanegen.out"
fi
exit "$checks"
