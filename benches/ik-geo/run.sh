#!/usr/bin/env bash
# kanegen's generated UR10 inverse kinematics against the `ik-geo` crate
# (IK-Geo, Elias & Wen), in the same run, on the same 1000 poses.
#
#   benches/ik-geo/run.sh                 # cmake if needed, accuracy test, criterion, callgrind
#   SKIP_BENCH=1 benches/ik-geo/run.sh    # accuracy test and instruction counts only
#
# `ik-geo` depends on `nlopt`, whose build script runs cmake; nothing else
# here needs it, so this crate is a workspace of its own (excluded from the
# root one) and `cargo test --workspace` never builds it.
#
# Environment: CMAKE (a cmake binary; by default `cmake` on PATH, else one
# pip-installed into a venv under target/), PYTHON (python3), CMAKE_PIP
# ("cmake>=3.5,<4": nlopt 2.7.1 asks for cmake_minimum_required 3.2, which
# CMake 4 refuses), NO_INSTALL=1 to skip pip, SKIP_BENCH=1 to skip
# criterion, SKIP_COUNT=1 to skip callgrind, CPU=n to pin the runs to core
# n with taskset. Extra arguments go to `cargo bench` (a criterion filter).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
PYTHON="${PYTHON:-python3}"
CMAKE_PIP="${CMAKE_PIP:-cmake>=3.5,<4}"
venv="$here/target/cmake-venv"
cd "$here"

# 1. cmake: the caller's, the system's, or one pip-installed into a venv
# (no root needed). The `cmake` crate that nlopt's build script uses reads
# the CMAKE variable.
if [[ -z "${CMAKE:-}" ]]; then
  if command -v cmake >/dev/null 2>&1; then
    CMAKE="$(command -v cmake)"
  else
    if [[ ! -x "$venv/bin/cmake" ]]; then
      [[ "${NO_INSTALL:-0}" == 1 ]] && { echo "no cmake on PATH or in $venv, and NO_INSTALL=1" >&2; exit 1; }
      echo "installing cmake ($CMAKE_PIP) into $venv ..." >&2
      "$PYTHON" -m venv "$venv"
      "$venv/bin/pip" install -q "$CMAKE_PIP"
    fi
    CMAKE="$venv/bin/cmake"
  fi
fi
export CMAKE
echo "cmake: $CMAKE ($("$CMAKE" --version | head -1))" >&2

pin=()
[[ -n "${CPU:-}" ]] && pin=(taskset -c "$CPU")

# 2. Accuracy: both solvers' solutions reproduce the poses (tests/accuracy.rs).
echo "== accuracy (cargo test --release)" >&2
cargo test --release -q -- --nocapture

# 3. Criterion, all solvers in the same run.
if [[ "${SKIP_BENCH:-0}" != 1 ]]; then
  echo "== criterion (cargo bench --bench ik)" >&2
  "${pin[@]}" cargo bench --bench ik -- "$@"
fi

# 4. Instructions per pose (callgrind; exact, unlike the wall clock here).
if [[ "${SKIP_COUNT:-0}" != 1 ]]; then
  command -v valgrind >/dev/null 2>&1 || { echo "no valgrind: apt-get install valgrind, or SKIP_COUNT=1" >&2; exit 1; }
  echo "== instructions per pose (cargo run --release --bin count)" >&2
  cargo build --release -q --bin count
  "$here/target/release/count"
fi

echo
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores visible; load average:$(uptime | sed 's/.*load average://')"
echo "$(rustc --version); ik-geo $(cargo tree -q -i ik-geo --depth 0 | awk '{print $2}')"
