#!/usr/bin/env bash
# Learned repertoires against the paper's 7-set: for each corpus, sets of 5 to 60 primitives
# learned from a random half (--train-fraction 0.5 --split-seed 1) at the 7-set's precision, each
# judged (refined strategy) on the other half; each size also with mirror images (--mirror). Run from the repository root after
# `cargo build --release -p decomp-cli`; writes the sets, tables and charts to $OUT (default
# target/learn); IMAGES=docs/images also copies the charts there.
set -euo pipefail
DECOMP=${DECOMP:-./target/release/decomp}
OUT=${OUT:-target/learn}
mkdir -p "$OUT"
for corpus in uci_chartraj pbdlib_2dletters; do
    data=../shared/data/$corpus
    sets=minjerk-7
    for mirror in "" mirror; do
        for k in 5 10 15 30 60; do
            name=$corpus${mirror:+-$mirror}-$k
            "$DECOMP" learn "$data" --size "$k" --precision 0.05 --seed 1 $([ -n "$mirror" ] && echo --mirror || echo --no-mirror) \
                --train-fraction 0.5 --split-seed 1 --out "$OUT/$name.ron" > "$OUT/$name.log" 2>&1
            sets=$sets,$OUT/$name.ron
        done
    done
    "$DECOMP" eval "$data" --sets "$sets" --strategies refined --train-fraction 0.5 --split-seed 1 \
        --json "$OUT/$corpus.json" --markdown "$OUT/$corpus.md" --plot "$OUT/$corpus-sizes.svg" > /dev/null
    cat "$OUT/$corpus.md"
    if [ -n "${IMAGES:-}" ]; then cp "$OUT/$corpus-sizes.svg" "$IMAGES/learned-$corpus.svg"; fi
done
