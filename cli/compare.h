/* raytrace-cli compare A B: how far two PPM/PFM images are apart. */
#ifndef RT_CLI_COMPARE_H
#define RT_CLI_COMPARE_H

#include "options.h"

/* Reads opts->compare[0] and [1] and prints, one "name: value" per line on
 * stdout, rmse, psnr (dB, peak 1; "inf" for equal images), max_abs (largest
 * per-channel difference), differing (pixels with any channel different),
 * differing_8bit (pixels whose 8-bit codes differ under opts->encoding,
 * linear by default) and pixels. Returns the exit status: 0 when it could
 * compare, 2 for an unreadable, malformed or mismatched image (a message
 * naming the file on stderr), 1 when out of memory or stdout fails. */
int rt_cli_compare(const rt_cli_options *opts);

#endif
