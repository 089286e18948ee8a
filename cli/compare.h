/* raytrace-cli compare A B: how far two PPM/PFM images are apart. */
#ifndef RT_CLI_COMPARE_H
#define RT_CLI_COMPARE_H

#include "options.h"

/* Reads opts->compare[0] and [1] (each at most opts->max_input bytes, or
 * RT_IMAGE_READ_MAX_BYTES) and prints, one "name: value" per line on stdout,
 * rmse, psnr (dB, peak 1; "inf" for equal images), max_abs (largest
 * per-channel difference), differing (pixels with any channel different),
 * differing_8bit (pixels whose 8-bit codes differ under opts->encoding,
 * linear by default), pixels, and nonfinite_a and nonfinite_b (NaN or
 * infinite samples; with any, rmse and max_abs are inf and psnr -inf).
 * Returns the exit status: 0 when it could compare two finite images, 2 for
 * an unreadable, malformed, too long or mismatched image (a message naming
 * the file on stderr), 1 when either image holds NaN or infinity (a message
 * saying so), when out of memory or when stdout fails. */
int rt_cli_compare(const rt_cli_options *opts);

#endif
