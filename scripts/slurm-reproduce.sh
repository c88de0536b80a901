#!/usr/bin/env bash
# Figs. 1-5 of Khalil & Garzo (2014) on a SLURM cluster: one `enskog reproduce --shard I/N` per array task,
# then one `enskog merge` that runs only when every task succeeded (docs/reproduction.md).
#
#   scripts/slurm-reproduce.sh submit FIG PRESET SHARDS OUTDIR [ENSKOG]
#       e.g. scripts/slurm-reproduce.sh submit all paper 64 /scratch/$USER/enskog-paper
#
# submits  sbatch --array=1-SHARDS  (this script in `task` mode) and  sbatch --dependency=afterok:ARRAY  (merge).
# Every point has its own seed (figure, point, method, replica), so the numbers do not depend on SHARDS, on the
# node that ran a shard, or on a requeue: a task killed part-way loses only its point in progress, and
# re-submitting the same command computes only the missing points (finished point files are skipped).
set -euo pipefail

mode="${1:-}"
case "$mode" in
submit)
    fig="$2"; preset="$3"; shards="$4"; out="$5"; bin="${6:-enskog}"
    mkdir -p "$out/logs"
    array=$(sbatch --parsable --job-name="enskog-$fig-$preset" --array="1-$shards" \
        --cpus-per-task="${CPUS_PER_TASK:-2}" --time="${TASK_TIME:-04:00:00}" \
        --output="$out/logs/shard-%a.out" --error="$out/logs/shard-%a.err" \
        "$0" task "$fig" "$preset" "$shards" "$out" "$bin")
    array="${array%%;*}"
    merge=$(sbatch --parsable --job-name="enskog-merge" --dependency="afterok:$array" \
        --output="$out/logs/merge.out" --error="$out/logs/merge.err" \
        --wrap="$bin merge '$out/points' --out '$out'")
    echo "array job $array ($shards shards), merge job $merge -> $out"
    ;;
task)
    fig="$2"; preset="$3"; shards="$4"; out="$5"; bin="${6:-enskog}"
    shard="${SLURM_ARRAY_TASK_ID:?not inside a SLURM array task}"
    export RAYON_NUM_THREADS="${SLURM_CPUS_PER_TASK:-1}"
    exec "$bin" reproduce "$fig" --preset "$preset" --shard "$shard/$shards" --out "$out/points"
    ;;
*)
    sed -n '2,12p' "$0" >&2
    exit 2
    ;;
esac
