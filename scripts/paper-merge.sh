#!/usr/bin/env bash
# Merge one finished figure of the paper preset from the committed point files into docs/figures/reproduce-paper/.
#   scripts/paper-merge.sh fig4 [ENSKOG]
# The theory requests span all figures, and `enskog merge` demands complete requests, so the merge takes every
# theory point file plus the simulation files of this figure only (as tests/reproduce_paper.rs does).
set -euo pipefail
fig=$1
enskog=${2:-enskog}
points=docs/figures/reproduce-paper/points
out=docs/figures/reproduce-paper
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir "$scratch/points" "$scratch/out"
for f in "$points"/*.json; do
  case "$(basename "$f")" in
    *-md.json|*-dsmc.json|*-dsmc-exact.json) [[ $(basename "$f") == "$fig"-* ]] && cp "$f" "$scratch/points/" ;;
    *) cp "$f" "$scratch/points/" ;;
  esac
done
"$enskog" merge "$scratch/points" --out "$scratch/out" > /dev/null 2>&1
cp "$scratch/out/$fig".{csv,json,md,png,svg} "$out/"
echo "merged $fig into $out"
