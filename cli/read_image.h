/* Reading an image named on the command line (compare, stitch), with the
 * message a user needs when it cannot be read. */
#ifndef RT_CLI_READ_IMAGE_H
#define RT_CLI_READ_IMAGE_H

#include <stddef.h>
#include "raytrace.h"

/* Reads path (at most max_bytes) into *img. On failure prints
 * "raytrace-cli: CMD: PATH: why" and returns the exit status: 1 out of
 * memory, else 2. */
int rt_cli_read_image(const char *cmd, const char *path, size_t max_bytes, rt_image *img);

#endif
