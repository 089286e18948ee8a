#!/bin/bash
# A Slurm job array over the frames of an orbit: task T of N renders its
# share, frames FRAMES*T/N .. FRAMES*(T+1)/N - 1, named as in one whole run.
#   sbatch --array=0-99 slurm_frames.sbatch SCENE FRAMES OUTDIR [CLI OPTION...]
# (the array's size sets N). RAYTRACE_CLI names the renderer (default
# raytrace-cli on the PATH).
#SBATCH --job-name=raytrace-frames
#SBATCH --cpus-per-task=1
#SBATCH --output=raytrace-frames-%A_%a.log
set -euo pipefail
(($# >= 3)) || { echo "usage: sbatch --array=0-N $0 SCENE FRAMES OUTDIR [CLI OPTION...]" >&2; exit 2; }
scene=$1 frames=$2 out=$3
shift 3
task=${SLURM_ARRAY_TASK_ID:?run this as a Slurm array job (sbatch --array=...)}
tasks=${SLURM_ARRAY_TASK_COUNT:-$((${SLURM_ARRAY_TASK_MAX:-$task} + 1))}
first=$((frames * task / tasks))
last=$((frames * (task + 1) / tasks - 1))
((last >= first)) || exit 0 # more tasks than frames
mkdir -p "$out"
exec "${RAYTRACE_CLI:-raytrace-cli}" -q --frames "$frames" --frame-range "$first-$last" -o "$out/f%04d.ppm" \
    "$@" "$scene"
