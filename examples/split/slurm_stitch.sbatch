#!/bin/bash
# The stitch step after slurm_tiles.sbatch (submit it with
# --dependency=afterok:JOBID): joins TILEDIR's tiles into OUT.
#   sbatch --dependency=afterok:$jid slurm_stitch.sbatch TILEDIR OUT
#SBATCH --job-name=raytrace-stitch
#SBATCH --cpus-per-task=1
#SBATCH --output=raytrace-stitch-%j.log
set -euo pipefail
(($# == 2)) || { echo "usage: sbatch $0 TILEDIR OUT" >&2; exit 2; }
dir=$1 out=$2
ext=${out##*.}
exec "${RAYTRACE_CLI:-raytrace-cli}" stitch -o "$out" "$dir"/tile_*."$ext"
