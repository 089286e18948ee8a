/* The stitch subcommand (see stitch.h). */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "raytrace.h"
#include "escape.h"
#include "output.h"
#include "read_image.h"
#include "stitch.h"

/* A tile read: where it lies, and the file's format. */
typedef struct tile {
    rt_image_place place;
    int width, height;
    rt_cli_format format;
} tile;

static int stitch_fail(const char *path, const char *fmt, const char *a, const char *b)
{
    char shown[RT_CLI_PATH_SHOWN];
    fprintf(stderr, "raytrace-cli: stitch: %s: ", rt_cli_escape(path, shown, sizeof shown));
    fprintf(stderr, fmt, a, b);
    fputc('\n', stderr);
    return 2;
}

/* The format a file's first bytes name (the image reader has checked them). */
static rt_cli_format format_of(const char *path)
{
    unsigned char magic[2] = {0, 0};
    FILE *f = rt_file_open(path, "rb");
    if (f) {
        if (fread(magic, 1, 2, f) != 2)
            magic[1] = 0;
        fclose(f);
    }
    return magic[1] == 'F' || magic[1] == 'f' ? RT_CLI_FORMAT_PFM : RT_CLI_FORMAT_PPM;
}

static const char *format_name(rt_cli_format f)
{
    return f == RT_CLI_FORMAT_PFM ? "PFM" : "PPM";
}

/* True if tiles a and b share a pixel; *x, *y: the first. */
static int overlap(const tile *a, const tile *b, int *x, int *y)
{
    int x0 = a->place.x > b->place.x ? a->place.x : b->place.x;
    int y0 = a->place.y > b->place.y ? a->place.y : b->place.y;
    int x1 = a->place.x + a->width < b->place.x + b->width ? a->place.x + a->width : b->place.x + b->width;
    int y1 = a->place.y + a->height < b->place.y + b->height ? a->place.y + a->height : b->place.y + b->height;
    *x = x0, *y = y0;
    return x0 < x1 && y0 < y1;
}

/* The first pixel (row by row) of the full image no tile covers; the tiles
 * do not overlap and cover fewer pixels than it has, so there is one. */
static int first_gap(const tile *t, int n, int fw, int fh, int *gx, int *gy)
{
    size_t bits = (size_t)fw * (size_t)fh, i;
    unsigned char *covered = calloc(bits / 8 + 1, 1);
    int k, x, y;
    if (!covered)
        return -1;
    for (k = 0; k < n; k++)
        for (y = t[k].place.y; y < t[k].place.y + t[k].height; y++)
            for (x = t[k].place.x; x < t[k].place.x + t[k].width; x++) {
                i = (size_t)y * (size_t)fw + (size_t)x;
                covered[i / 8] |= (unsigned char)(1u << (i % 8));
            }
    for (i = 0; i < bits && (covered[i / 8] >> (i % 8) & 1u); i++)
        ;
    free(covered);
    *gx = (int)(i % (size_t)fw), *gy = (int)(i / (size_t)fw);
    return 0;
}

/* Reads tile k into t[k] and pastes it into *full (created from the first
 * tile's full size); 0, or the exit status after a message. */
static int stitch_read(const rt_cli_options *o, int k, tile *t, rt_image *full, size_t max_bytes)
{
    const char *path = o->tiles[k];
    rt_image img;
    char w[64], f[64];
    int rc, j;
    if ((rc = rt_cli_read_image("stitch", path, max_bytes, &img)) != 0)
        return rc;
    t[k].place = img.place;
    t[k].width = img.width, t[k].height = img.height;
    t[k].format = format_of(path);
    if (img.place.full_width == 0) {
        rt_image_free(&img);
        return stitch_fail(path, "not a tile: no '# raytrace crop' comment in its header (render it with --crop)%s%s",
                           "", "");
    }
    if (k == 0 && (rc = rt_image_create(full, img.place.full_width, img.place.full_height, NULL)) != RT_OK) {
        rt_image_free(&img);
        fprintf(stderr, "raytrace-cli: stitch: %s\n", rt_status_string((rt_status)rc));
        return rc == RT_ERR_NO_MEMORY ? 1 : 2;
    }
    snprintf(w, sizeof w, "%d x %d", img.place.full_width, img.place.full_height);
    snprintf(f, sizeof f, "%d x %d", full->width, full->height);
    if (img.place.full_width != full->width || img.place.full_height != full->height) {
        rt_image_free(&img);
        return stitch_fail(path, "a tile of a %s image, but the first tile's is %s", w, f);
    }
    if (t[k].format != t[0].format) {
        rt_image_free(&img);
        return stitch_fail(path, "a %s file, but the first tile is %s", format_name(t[k].format),
                           format_name(t[0].format));
    }
    for (j = 0; j < img.height; j++)
        memcpy(rt_image_at(full, img.place.x, img.place.y + j), rt_image_at(&img, 0, j),
               (size_t)img.width * 3 * sizeof(float));
    rt_image_free(&img);
    return 0;
}

/* Every pixel once: no two tiles overlap, and their areas add up. */
static int stitch_cover(const rt_cli_options *o, const tile *t, const rt_image *full)
{
    uint64_t area = 0;
    int a, b, x, y;
    char where[64], other[RT_CLI_PATH_SHOWN];
    for (a = 0; a < o->n_tiles; a++) {
        area += (uint64_t)t[a].width * (uint64_t)t[a].height;
        for (b = 0; b < a; b++)
            if (overlap(&t[a], &t[b], &x, &y)) {
                snprintf(where, sizeof where, "(%d, %d)", x, y);
                return stitch_fail(o->tiles[a], "overlaps %s at pixel %s",
                                   rt_cli_escape(o->tiles[b], other, sizeof other), where);
            }
    }
    if (area == (uint64_t)full->width * (uint64_t)full->height)
        return 0;
    if (first_gap(t, o->n_tiles, full->width, full->height, &x, &y) != 0) {
        fprintf(stderr, "raytrace-cli: stitch: %s\n", rt_status_string(RT_ERR_NO_MEMORY));
        return 1;
    }
    fprintf(stderr, "raytrace-cli: stitch: the tiles leave pixel (%d, %d) of the %d x %d image uncovered (%llu "
                    "pixels in all)\n",
            x, y, full->width, full->height,
            (unsigned long long)((uint64_t)full->width * (uint64_t)full->height - area));
    return 2;
}

int rt_cli_stitch(const rt_cli_options *o)
{
    size_t max_bytes = o->max_input ? o->max_input : RT_IMAGE_READ_MAX_BYTES;
    char err[RT_CLI_PATH_MAX + 512];
    rt_image full;
    tile *t;
    rt_cli_write_result wr;
    rt_cli_format fmt;
    int k, rc = 0;
    memset(&full, 0, sizeof full);
    rt_cli_signals_install();
    if (rt_cli_output_check(o->output, NULL, err, sizeof err) != 0) {
        fprintf(stderr, "raytrace-cli: stitch: %s\n", err);
        return 2;
    }
    if ((t = calloc((size_t)o->n_tiles, sizeof *t)) == NULL) {
        fprintf(stderr, "raytrace-cli: stitch: %s\n", rt_status_string(RT_ERR_NO_MEMORY));
        return 1;
    }
    for (k = 0; k < o->n_tiles && rc == 0; k++)
        rc = stitch_read(o, k, t, &full, max_bytes);
    if (rc == 0)
        rc = stitch_cover(o, t, &full);
    fmt = t[0].format;
    free(t);
    if (rc != 0) {
        rt_image_free(&full);
        return rc;
    }
    /* 8-bit codes read as code / 255 encode back to themselves (linear) */
    wr = rt_cli_output_write(&full, o->output, fmt, RT_ENCODING_LINEAR, err, sizeof err);
    rt_image_free(&full);
    if (wr == RT_CLI_WRITE_INTERRUPTED)
        return rt_cli_signal_die();
    if (wr != RT_CLI_WRITE_OK) {
        fprintf(stderr, "raytrace-cli: stitch: %s\n", err);
        return 1;
    }
    return 0;
}
