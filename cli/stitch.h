/* raytrace-cli stitch -o OUT TILE...: the --crop tiles of one image joined
 * into the file a whole render writes. */
#ifndef RT_CLI_STITCH_H
#define RT_CLI_STITCH_H

#include "options.h"

/* Reads opts->tiles (each at most opts->max_input bytes, or
 * RT_IMAGE_READ_MAX_BYTES): every one must carry a crop comment (its place
 * in the full image), all of one full size and one format (PPM or PFM),
 * and together they must cover the full image exactly, no pixel twice and
 * none missed. Then writes the full image to opts->output as the render
 * would have (the same header, no comment, the same bytes). Checks the
 * output path first. Returns the exit status: 0 written; 2 for a tile that
 * cannot be read or does not fit (a message naming it, and no output); 1
 * out of memory or when writing fails. */
int rt_cli_stitch(const rt_cli_options *opts);

#endif
