#!/usr/bin/env bash
# The learning choices of docs/algorithm.md Section 14, measured over clustering seeds: for each
# corpus (pbdlib letters with mirror images, UCI characters with and without), 15 primitives are
# learned from the training half (--train-fraction 0.5 --split-seed 1) with seeds 1-6 and the
# given `decomp learn` options, and each set is judged (refined strategy) on the other half.
# Prints one line per corpus: the mean training and held-out segment counts over the seeds, then
# each seed's "training segments / held-out segments per demonstration / retention".
#
#   cargo build --release -p decomp-cli
#   docs/learn-choices.sh                          # the defaults
#   docs/learn-choices.sh --pairings time --rounds 8
#
# DECOMP names the binary (default ./target/release/decomp), OUT the scratch folder; SEEDS the
# seeds (default "1 2 3 4 5 6"). About a minute per corpus with the defaults. Needs python3 to
# read eval's JSON.
set -euo pipefail
DECOMP=${DECOMP:-./target/release/decomp}
OUT=${OUT:-target/learn-choices}
SEEDS=${SEEDS:-1 2 3 4 5 6}
mkdir -p "$OUT"
for corpus in "pbdlib_2dletters --mirror" "uci_chartraj --mirror" "uci_chartraj --no-mirror"; do
    read -r name mirror <<< "$corpus"
    runs=""
    for seed in $SEEDS; do
        set_file=$OUT/$name$([ "$mirror" = --mirror ] && echo -mirror)-$seed.ron
        "$DECOMP" learn "../shared/data/$name" --size 15 --precision 0.05 --seed "$seed" \
            --train-fraction 0.5 --split-seed 1 $mirror "$@" --out "$set_file" > "$set_file.log" 2>&1
        training=$(sed -n 's/.* \([0-9]*\) segments on the corpus.*/\1/p' "$set_file.log")
        "$DECOMP" eval "../shared/data/$name" --sets "$set_file" --strategies refined \
            --train-fraction 0.5 --split-seed 1 --json "$set_file.json" > /dev/null
        runs="$runs $training:$set_file.json"
    done
    python3 - "$name${mirror:+ $mirror}" $runs <<'EOF'
import json, sys
label, runs = sys.argv[1], [r.split(":", 1) for r in sys.argv[2:]]
rows = [(int(t), json.load(open(j))["rows"][0]) for t, j in runs]
train = sum(t for t, _ in rows) / len(rows)
test = sum(r["mean_segments"] for _, r in rows) / len(rows)
each = " ".join(f'{t}/{r["mean_segments"]:.4f}/{r["retention"]:.3f}' for t, r in rows)
print(f"{label}: training {train:.1f}, held out {test:.4f} | {each}")
EOF
done
