#!/usr/bin/env bash
# Reruns the measurements behind the choices in docs/algorithm.md (tables in docs/quality.md).
# Needs ../shared/data (the project's shared data folder) beside the repository.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p decomp-cli
D=./target/release/decomp
UCI=../shared/data/uci_chartraj
SYN="synthetic:100:1 synthetic:100:2"
run() { echo; echo "\$ decomp eval $*"; echo; $D eval "$@" | cut -d'|' -f1-4,8-; }

echo "## Stop test (refined)"
for rule in "--stop-rule crossing" "--stop-rule band" "--stop-rule within --tolerance 1" \
            "--stop-rule within --tolerance 1.25" "--stop-rule within --tolerance 1.5" \
            "--stop-rule within --tolerance 2"; do
  # shellcheck disable=SC2086
  run $SYN $UCI --sets minjerk-7,minjerk-51 --strategies refined $rule
done

echo "## Drawing area floor (refined)"
for f in 0.1 0.25 0.5; do
  run $UCI synthetic:100:1 --sets minjerk-7,minjerk-51 --strategies refined --area-floor $f
done

echo "## Alignment"
for a in time arclength best; do
  run synthetic:100:1 synthetic:100:1:0.01 $UCI --sets minjerk-7,minjerk-51 --strategies paper,refined --align $a
done

echo "## The paper's loop: readings of the open points"
for rule in crossing band within; do
  for a in time arclength; do
    run synthetic:100:1 $UCI --sets minjerk-7,minjerk-51 --strategies paper --stop-rule $rule --align $a
  done
done

echo "## Noise allowance and anchors (refined, noisy synthetic seeds 1 and 2)"
cargo run --release -q -p decomp-eval --example noise_allowance -- 0,2,3,4,5
