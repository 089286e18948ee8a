#!/bin/bash
# A Slurm job array over the TX x TY tiles of one image (task T renders tile
# T, row by row); stitch them with slurm_stitch.sbatch as a dependent job:
#   jid=$(sbatch --parsable --array=0-15 slurm_tiles.sbatch SCENE 3840 2160 4 4 tiles)
#   sbatch --dependency=afterok:$jid slurm_stitch.sbatch tiles frame.ppm
# Tiles are PPM (TILE_FORMAT=pfm for PFM). RAYTRACE_CLI names the renderer.
#SBATCH --job-name=raytrace-tiles
#SBATCH --cpus-per-task=1
#SBATCH --output=raytrace-tiles-%A_%a.log
set -euo pipefail
(($# >= 6)) || { echo "usage: sbatch --array=0-N $0 SCENE WIDTH HEIGHT TX TY TILEDIR [CLI OPTION...]" >&2; exit 2; }
scene=$1 w=$2 h=$3 tx=$4 ty=$5 dir=$6
shift 6
task=${SLURM_ARRAY_TASK_ID:?run this as a Slurm array job (sbatch --array=...)}
((task < tx * ty)) || exit 0
i=$((task % tx)) j=$((task / tx))
x0=$((w * i / tx)) x1=$((w * (i + 1) / tx)) y0=$((h * j / ty)) y1=$((h * (j + 1) / ty))
crop=$x0,$y0,$((x1 - x0)),$((y1 - y0))
mkdir -p "$dir"
exec "${RAYTRACE_CLI:-raytrace-cli}" -q -W "$w" -H "$h" --crop "$crop" -o "$dir/tile_$crop.${TILE_FORMAT:-ppm}" \
    "$@" "$scene"
