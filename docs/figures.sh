#!/usr/bin/env bash
# Regenerates the pictures in docs/images with the decomp command (run from the repository root).
# Needs only the Rust toolchain; the real letters come from tests/fixtures.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p decomp-cli
ROOT=$(pwd)
D=$ROOT/target/release/decomp
OUT=$ROOT/docs/images
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$OUT"

# The README picture: the built-in demo.
$D demo --out "$OUT/demo.svg" > /dev/null

# Fig. 5 in spirit: one synthetic trajectory of three minjerk-51 primitives, read by both sets.
$D generate --out "$TMP/clean" --count 1 --seed 1 > /dev/null
$D generate --out "$TMP/noisy" --count 1 --seed 1 --noise 0.01 > /dev/null
# (Run from the generated folders so that the pictures' titles do not name a temporary path.)
for set in minjerk-7 minjerk-51; do
  (cd "$TMP/clean" && $D decompose synthetic-0000.csv --set "$set" --svg "$OUT/synthetic-$set.svg" > /dev/null)
done
# Fig. 7 in spirit: the same trajectory with +-1 % noise, read by the 51-set.
(cd "$TMP/noisy" && $D decompose synthetic-0000.csv --svg "$OUT/synthetic-noisy-minjerk-51.svg" > /dev/null)
# Fig. 4 and 6 in spirit: real letters with both sets, the paper's loop and the refined one.
for letter in uci/h_01 pbdlib/W_demo01; do
  name=$(basename "$letter")
  for set in minjerk-7 minjerk-51; do
    for strategy in paper refined; do
      $D decompose "tests/fixtures/$letter.csv" --set "$set" --strategy "$strategy" \
        --svg "$OUT/$name-$set-$strategy.svg" > /dev/null
    done
  done
done
# Fig. 2 in spirit: the two paper sets, every primitive in its chord frame.
for set in minjerk-7 minjerk-51; do
  $D sets show "$set" --svg "$OUT/set-$set.svg" > /dev/null
done
# The support video in spirit: the paper's loop on a UCI "h", step by step.
$D animate tests/fixtures/uci/h_01.csv --strategy paper --size 480x360 --delay 800 \
  --out "$OUT/h_01-steps.gif" > /dev/null
# Primitive names and the brush band, as PNG.
$D decompose tests/fixtures/pbdlib/W_demo01.csv --draw-brush \
  --png "$OUT/W_demo01-names.png" > /dev/null
echo "figures written to $OUT"
