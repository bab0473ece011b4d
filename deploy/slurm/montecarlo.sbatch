#!/bin/bash
# dragfleet montecarlo as a Slurm job array: one array task per run (task k = run k, seed B + k, the same draws of
# the --vary values as a single `dragfleet montecarlo --runs N` campaign), each into $OUT/task-k; then merge them
# (deploy/slurm/README.md):
#
#   OUT=/scratch/$USER/mc-smoke SCENARIO=smoke sbatch --array=0-99 deploy/slurm/montecarlo.sbatch
#   dragfleet montecarlo --merge /scratch/$USER/mc-smoke/task-* --out /scratch/$USER/mc-smoke/merged
#
# Settings (environment, exported to the job by sbatch's default --export=ALL):
#   OUT        output root (required)
#   SCENARIO   bundled scenario name or JSON file (default smoke)
#   DRAGFLEET  the dragfleet binary (default: dragfleet on PATH)
#   DAYS       simulated days of each run (default: the scenario's)
#   SPAN       each run lasts max(the scenario's days, SPAN x its oracle bound) (montecarlo --span-over-oracle)
#   SEED_BASE  seed of run 0 (default: the scenario's)
#   VARY       space-separated KEY=LO:HI list, e.g. "authority_factor=0.6:1.0 density_fluctuation=0:0.3"
#SBATCH --job-name=dragfleet-mc
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=02:00:00
#SBATCH --output=%x-%A_%a.log
set -euo pipefail

: "${OUT:?set OUT to the output root}"
: "${SLURM_ARRAY_TASK_ID:?submit as an array job: sbatch --array=0-N-1 ...}"
DRAGFLEET="${DRAGFLEET:-dragfleet}"
SCENARIO="${SCENARIO:-smoke}"

args=(montecarlo --scenario "$SCENARIO" --first-run "$SLURM_ARRAY_TASK_ID" --runs 1 --jobs 1
      --out "$OUT/task-$SLURM_ARRAY_TASK_ID")
[[ -n "${DAYS:-}" ]] && args+=(--days "$DAYS")
[[ -n "${SPAN:-}" ]] && args+=(--span-over-oracle "$SPAN")
[[ -n "${SEED_BASE:-}" ]] && args+=(--seed-base "$SEED_BASE")
for v in ${VARY:-}; do args+=(--vary "$v"); done

mkdir -p "$OUT"
exec "$DRAGFLEET" "${args[@]}"
