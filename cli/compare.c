/* The compare subcommand (see compare.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "raytrace.h"
#include "compare.h"
#include "escape.h"
#include "read_image.h"

/* "name: value", with infinities spelt inf and -inf on every platform. */
static void print_real(const char *name, double v, int digits)
{
    if (isinf(v))
        printf("%s: %sinf\n", name, v < 0 ? "-" : "");
    else
        printf("%s: %.*g\n", name, digits, v);
}

/* A NaN or infinity in an image is reported, never taken for a match. */
static int compare_nonfinite(const char *path, long count)
{
    char shown[RT_CLI_PATH_SHOWN];
    if (count == 0)
        return 0;
    fprintf(stderr, "raytrace-cli: compare: %s holds %ld NaN or infinite sample%s; it matches no image\n",
            rt_cli_escape(path, shown, sizeof shown), count, count == 1 ? "" : "s");
    return 1;
}

int rt_cli_compare(const rt_cli_options *opts)
{
    rt_image a, b;
    rt_image_diff d;
    rt_encoding enc = opts->encoding < 0 ? RT_ENCODING_LINEAR : (rt_encoding)opts->encoding;
    size_t max_bytes = opts->max_input ? opts->max_input : RT_IMAGE_READ_MAX_BYTES;
    int rc;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    if ((rc = rt_cli_read_image("compare", opts->compare[0], max_bytes, &a)) != 0)
        return rc;
    if ((rc = rt_cli_read_image("compare", opts->compare[1], max_bytes, &b)) != 0) {
        rt_image_free(&a);
        return rc;
    }
    if (rt_image_compare(&a, &b, enc, &d) != RT_OK) {
        char sa[RT_CLI_PATH_SHOWN], sb[RT_CLI_PATH_SHOWN];
        fprintf(stderr, "raytrace-cli: compare: %s is %dx%d but %s is %dx%d\n",
                rt_cli_escape(opts->compare[0], sa, sizeof sa), a.width, a.height,
                rt_cli_escape(opts->compare[1], sb, sizeof sb), b.width, b.height);
        rt_image_free(&a);
        rt_image_free(&b);
        return 2;
    }
    print_real("rmse", d.rmse, 9);
    print_real("psnr", d.psnr, 6);
    print_real("max_abs", d.max_abs, 9);
    printf("differing: %ld\n", d.differing);
    printf("differing_8bit: %ld\n", d.differing_8bit);
    printf("pixels: %ld\n", (long)a.width * (long)a.height);
    printf("nonfinite_a: %ld\n", d.nonfinite_a);
    printf("nonfinite_b: %ld\n", d.nonfinite_b);
    rt_image_free(&a);
    rt_image_free(&b);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "raytrace-cli: compare: writing to stdout: %s\n", strerror(errno));
        return 1;
    }
    rc = compare_nonfinite(opts->compare[0], d.nonfinite_a);
    return compare_nonfinite(opts->compare[1], d.nonfinite_b) || rc;
}
