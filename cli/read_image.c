/* Reading an image named on the command line (see read_image.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "escape.h"
#include "read_image.h"

int rt_cli_read_image(const char *cmd, const char *path, size_t max_bytes, rt_image *img)
{
    rt_status st = rt_image_read_limited(path, img, NULL, max_bytes);
    char shown[RT_CLI_PATH_SHOWN];
    FILE *f;
    if (st == RT_OK)
        return 0;
    rt_cli_escape(path, shown, sizeof shown);
    if (st == RT_ERR_IO && (f = rt_file_open(path, "rb")) == NULL) {
        fprintf(stderr, "raytrace-cli: %s: %s: %s\n", cmd, shown, strerror(errno));
        return 2;
    }
    if (st == RT_ERR_IO && f)
        fclose(f);
    if (st == RT_ERR_INPUT_TOO_LARGE)
        fprintf(stderr, "raytrace-cli: %s: %s: larger than the input limit of %zu bytes (--max-input)\n",
                cmd, shown, max_bytes);
    else if (st == RT_ERR_TOO_LARGE)
        fprintf(stderr, "raytrace-cli: %s: %s: image larger than %d pixels a side or %ld pixels\n",
                cmd, shown, RT_IMAGE_MAX_SIDE, (long)RT_IMAGE_MAX_PIXELS);
    else
        fprintf(stderr, "raytrace-cli: %s: %s: %s\n", cmd, shown,
                st == RT_ERR_IO ? "cannot read the file (is it a directory?)"
                : st == RT_ERR_FORMAT ? "not a PPM (P6/P3) or PFM image, or malformed"
                                      : rt_status_string(st));
    return st == RT_ERR_NO_MEMORY ? 1 : 2;
}
