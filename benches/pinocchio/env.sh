# Shared by run.sh (UR10) and quadruped.sh (issue 23): pip install of the
# Pinocchio wheel and the header-only wheels it lacks, the paths and
# compile flags, the `stale` rebuild test and the URDF loader library
# (loader.cpp -> BUILD_DIR/libur10loader.so). Sourced, not run; sets here,
# repo, PYTHON, PIN_VERSION, BUILD_DIR, CXX, PREFIX, LIB, pin_ver, COMMON,
# PARSER_DEFS, RPATH. NO_INSTALL=1 skips pip.
# shellcheck shell=bash
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
PYTHON="${PYTHON:-python3}"
PIN_VERSION="${PIN_VERSION:-4.1.0}"
BUILD_DIR="${BUILD_DIR:-$here/build}"
CXX="${CXX:-g++}"

# 1. Install. The `pin` wheel (cmeel) ships Pinocchio's headers and shared
# libraries, but not Eigen's or urdfdom_headers' headers (they are only in
# its "build" extra); those two come as cmeel wheels as well.
if [[ "${NO_INSTALL:-0}" != 1 ]]; then
  "$PYTHON" -m pip install -q "pin==$PIN_VERSION" "cmeel-eigen==3.4.1" "cmeel-urdfdom-headers==3.0.0"
fi

# 2. Paths: everything is under site-packages/cmeel.prefix.
PREFIX="$("$PYTHON" -c 'import cmeel, pathlib; print(pathlib.Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix")')"
[[ -f "$PREFIX/include/pinocchio/config.hpp" ]] || { echo "no Pinocchio headers under $PREFIX" >&2; exit 1; }
[[ -f "$PREFIX/include/eigen3/Eigen/Core" ]] || { echo "no Eigen headers under $PREFIX (pip install cmeel-eigen)" >&2; exit 1; }
LIB="$PREFIX/lib"
pin_ver="$(sed -n 's/^# *define PINOCCHIO_\(MAJOR\|MINOR\|PATCH\)_VERSION \([0-9]*\)/\2/p' "$PREFIX/include/pinocchio/config.hpp" | paste -sd.)"

# The compile definitions the wheel's CMake targets export (pinocchio_headers,
# pinocchio_parsers), minus PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION for the
# benchmark so every algorithm is instantiated with the benchmark's flags.
COMMON=(-std=c++17 -DNDEBUG
  -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30
  -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12
  -I"$PREFIX/include" -I"$PREFIX/include/eigen3"
  -I"$PREFIX/include/urdfdom_headers" -I"$PREFIX/include/urdfdom")
PARSER_DEFS=(-DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION -DPINOCCHIO_WITH_URDFDOM
  -DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3 -DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0
  -DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0)
RPATH=(-L"$LIB" -Wl,-rpath,"$LIB")

mkdir -p "$BUILD_DIR"
# Rebuild when the output ($1) is missing, was built with a different command
# line ($2, kept next to it in <output>.cmd) or is older than a source ($3...).
stale() {
  local out="$1" cmd="$2" src
  shift 2
  [[ -f "$out" ]] && [[ "$(cat "$out.cmd" 2>/dev/null)" == "$cmd" ]] || return 0
  for src in "$@"; do [[ "$src" -nt "$out" ]] && return 0; done
  return 1
}

# 3. Build. URDF loading: its own shared library, generic x86-64, hidden
# visibility (see loader.cpp for why).
cmd=("$CXX" -O3 -fPIC -shared -fvisibility=hidden -fvisibility-inlines-hidden
  "${COMMON[@]}" "${PARSER_DEFS[@]}" "$here/loader.cpp" -o "$BUILD_DIR/libur10loader.so"
  "${RPATH[@]}" -lpinocchio_parsers -lpinocchio_default -lboost_serialization
  -lboost_filesystem -lurdfdom_model)
if stale "$BUILD_DIR/libur10loader.so" "${cmd[*]}" "$here/loader.cpp"; then
  echo "building libur10loader.so ..." >&2
  "${cmd[@]}"
  echo "${cmd[*]}" > "$BUILD_DIR/libur10loader.so.cmd"
fi
