#!/usr/bin/env bash
# Figs. 1-5 on one workstation with GNU parallel: SHARDS single-threaded shards, JOBS at a time, then merge.
#   scripts/parallel-reproduce.sh FIG PRESET SHARDS JOBS OUTDIR     e.g.  all quick 8 2 out-quick
set -euo pipefail
fig="$1"; preset="$2"; shards="$3"; jobs="$4"; out="$5"; bin="${ENSKOG:-enskog}"
export RAYON_NUM_THREADS=1
if command -v parallel > /dev/null; then
    parallel -j "$jobs" --halt now,fail=1 \
        "$bin" reproduce "$fig" --preset "$preset" --shard {}/"$shards" --out "$out/points" ::: $(seq "$shards")
else
    # The same without GNU parallel.
    seq "$shards" | xargs -P "$jobs" -I{} \
        "$bin" reproduce "$fig" --preset "$preset" --shard {}/"$shards" --out "$out/points"
fi
"$bin" merge "$out/points" --out "$out"
