#!/usr/bin/env bash
# The generated C for the UR10 beside the generated Rust: line count,
# compile time, time per call (same loop in both languages) and exact
# instruction counts per call (callgrind).
#
#   benches/c/run.sh                       # everything, prints the tables
#   REPEATS=5 ITERS=20000 benches/c/run.sh # quicker, noisier
#
# Environment: CC (cc), BUILD_DIR (target/c-bench), REPEATS (21),
# ITERS (100000), EXTRA_GENERATE (extra `kanegen generate` arguments),
# NO_CALLGRIND=1 to skip the instruction counts.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
CC="${CC:-cc}"
BUILD_DIR="${BUILD_DIR:-$repo/target/c-bench}"
REPEATS="${REPEATS:-21}"
ITERS="${ITERS:-100000}"
cd "$repo"
mkdir -p "$BUILD_DIR"

# 1. Generate, count, compile (the README's flags), timed.
# shellcheck disable=SC2086
cargo run --release -q -- generate robots/ur10.toml --lang c --out "$BUILD_DIR" ${EXTRA_GENERATE:-} 2>/dev/null
echo "lines: $(wc -l < "$BUILD_DIR/ur10.c") ur10.c + $(wc -l < "$BUILD_DIR/ur10.h") ur10.h"
FLAGS=(-std=c99 -Wall -Wextra -Wpedantic -Werror)
for opt in -O2 -O3; do
  start=$(date +%s.%N)
  "$CC" "${FLAGS[@]}" "$opt" -c "$BUILD_DIR/ur10.c" -o "$BUILD_DIR/ur10$opt.o"
  end=$(date +%s.%N)
  printf 'compile %s: %.1f s\n' "$opt" "$(echo "$end - $start" | bc)"
  "$CC" -std=c99 -D_POSIX_C_SOURCE=199309L "$opt" -Wall -Wextra -I"$BUILD_DIR" \
    -o "$BUILD_DIR/bench$opt" "$here/bench.c" "$BUILD_DIR/ur10$opt.o" -lm
done

# 2. Rust at opt-level 3 (the release profile) and 2.
cargo build --release -q -p ur10-generated --example timing
cp target/release/examples/timing "$BUILD_DIR/timing-O3"
CARGO_PROFILE_RELEASE_OPT_LEVEL=2 cargo build --release -q -p ur10-generated --example timing
cp target/release/examples/timing "$BUILD_DIR/timing-O2"

# 3. Time: the four builds one after the other, function by function.
for b in bench-O2 timing-O2 bench-O3 timing-O3; do
  "$BUILD_DIR/$b" time "$REPEATS" "$ITERS" > "$BUILD_DIR/$b.tsv"
done
echo
echo "| function | C -O2 (ns) | Rust opt-level 2 (ns) | C -O3 (ns) | Rust opt-level 3 (ns) |"
echo "|---|---|---|---|---|"
join -t $'\t' --nocheck-order <(cut -f2,3 "$BUILD_DIR/bench-O2.tsv") <(cut -f2,3 "$BUILD_DIR/timing-O2.tsv") \
  | join -t $'\t' --nocheck-order - <(cut -f2,3 "$BUILD_DIR/bench-O3.tsv") \
  | join -t $'\t' --nocheck-order - <(cut -f2,3 "$BUILD_DIR/timing-O3.tsv") \
  | awk -F'\t' '{ printf "| `%s` | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5 }'

# 4. Instructions per call, exact: (N = 1000 calls − N = 0) / 1000.
[[ "${NO_CALLGRIND:-0}" == 1 ]] && exit 0
command -v valgrind > /dev/null || { echo "no valgrind: instruction counts skipped"; exit 0; }
count() { # program function n
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
echo
echo "| function | C -O2 (instructions) | Rust opt-level 2 | C -O3 | Rust opt-level 3 |"
echo "|---|---|---|---|---|"
per_call() { # program function
  echo $(( ($(count "$BUILD_DIR/$1" count "$2" 1000) - $(count "$BUILD_DIR/$1" count "$2" 0)) / 1000 ))
}
cut -f2 "$BUILD_DIR/bench-O2.tsv" | while read -r f; do
  echo "| \`$f\` | $(per_call bench-O2 "$f") | $(per_call timing-O2 "$f") | $(per_call bench-O3 "$f") | $(per_call timing-O3 "$f") |"
done
