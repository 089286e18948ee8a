/* The compare subcommand (see compare.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "raytrace.h"
#include "compare.h"

/* Reads one image; on failure says why and returns the exit status. */
static int rt_cli_compare_read(const char *path, rt_image *img)
{
    rt_status st = rt_image_read(path, img, NULL);
    FILE *f;
    if (st == RT_OK)
        return 0;
    if (st == RT_ERR_IO && (f = fopen(path, "rb")) == NULL) {
        fprintf(stderr, "raytrace-cli: compare: %s: %s\n", path, strerror(errno));
        return 2;
    }
    if (st == RT_ERR_IO && f)
        fclose(f);
    fprintf(stderr, "raytrace-cli: compare: %s: %s\n", path,
            st == RT_ERR_IO ? "cannot read the file (is it a directory?)"
                            : st == RT_ERR_FORMAT || st == RT_ERR_TOO_LARGE
                                  ? "not a PPM (P6/P3) or PFM image, or malformed"
                                  : rt_status_string(st));
    return st == RT_ERR_NO_MEMORY ? 1 : 2;
}

int rt_cli_compare(const rt_cli_options *opts)
{
    rt_image a, b;
    rt_image_diff d;
    rt_encoding enc = opts->encoding < 0 ? RT_ENCODING_LINEAR : (rt_encoding)opts->encoding;
    int rc;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    if ((rc = rt_cli_compare_read(opts->compare[0], &a)) != 0)
        return rc;
    if ((rc = rt_cli_compare_read(opts->compare[1], &b)) != 0) {
        rt_image_free(&a);
        return rc;
    }
    if (rt_image_compare(&a, &b, enc, &d) != RT_OK) {
        fprintf(stderr, "raytrace-cli: compare: %s is %dx%d but %s is %dx%d\n", opts->compare[0],
                a.width, a.height, opts->compare[1], b.width, b.height);
        rt_image_free(&a);
        rt_image_free(&b);
        return 2;
    }
    printf("rmse: %.9g\n", d.rmse);
    if (isinf(d.psnr))
        printf("psnr: inf\n");
    else
        printf("psnr: %.6g\n", d.psnr);
    printf("max_abs: %.9g\n", d.max_abs);
    printf("differing: %ld\n", d.differing);
    printf("differing_8bit: %ld\n", d.differing_8bit);
    printf("pixels: %ld\n", (long)a.width * (long)a.height);
    rt_image_free(&a);
    rt_image_free(&b);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "raytrace-cli: compare: writing to stdout: %s\n", strerror(errno));
        return 1;
    }
    return 0;
}
