/* PNG writing (png.h): the chunks, the row filters, and the rows fed one at
 * a time to the zlib stream of deflate.c, whose pieces become IDAT chunks. */
#include <string.h>
#include "alloc_internal.h"
#include "deflate_internal.h"
#include "image_internal.h"
#include "raytrace/png.h"

/* The PNG filter types (PNG 9.2). */
enum { FILTER_NONE, FILTER_SUB, FILTER_UP, FILTER_AVERAGE, FILTER_PAETH, FILTERS };

typedef struct png_writer {
    FILE *f;
    rt_allocator alloc;
    rt_status status;   /* the first failure */
    uint32_t crc[256];  /* CRC-32 of each byte, built for this file */
    rti_deflate *z;
    size_t row_bytes;   /* a row's samples: 3 or 6 bytes a pixel */
    size_t fill;        /* bytes of the current row so far */
    int bpp;            /* bytes a pixel, the filters' distance to the left */
    unsigned char *mem; /* the three rows below, one block */
    unsigned char *cur, *up, *out; /* this row, the one above (zeros for the
                                      first), the filter type and filtered row */
} png_writer;

/* ---- chunks ---- */

/* The table of the CRC-32 of PNG (ISO 3309, reflected polynomial
 * 0xedb88320) for each byte value. */
static void crc_init(uint32_t *t)
{
    uint32_t n, c;
    int k;
    for (n = 0; n < 256; n++) {
        for (c = n, k = 0; k < 8; k++)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        t[n] = c;
    }
}

static uint32_t crc_update(const uint32_t *t, uint32_t crc, const unsigned char *p, size_t n)
{
    while (n--)
        crc = t[(crc ^ *p++) & 0xff] ^ (crc >> 8);
    return crc;
}

static void be32(unsigned char *b, uint32_t v)
{
    b[0] = (unsigned char)((v >> 24) & 0xff);
    b[1] = (unsigned char)((v >> 16) & 0xff);
    b[2] = (unsigned char)((v >> 8) & 0xff);
    b[3] = (unsigned char)(v & 0xff);
}

static void bytes_put(png_writer *w, const unsigned char *p, size_t n)
{
    if (w->status == RT_OK && n > 0 && fwrite(p, 1, n, w->f) != n)
        w->status = RT_ERR_IO;
}

/* A chunk: its length, type, data and the CRC of type and data. */
static rt_status chunk_put(png_writer *w, const char *type, const unsigned char *data, size_t n)
{
    unsigned char head[8], tail[4];
    be32(head, (uint32_t)n);
    memcpy(head + 4, type, 4);
    be32(tail, crc_update(w->crc, crc_update(w->crc, 0xffffffffu, head + 4, 4), data, n) ^ 0xffffffffu);
    bytes_put(w, head, 8);
    bytes_put(w, data, n);
    bytes_put(w, tail, 4);
    return w->status;
}

/* The zlib stream's sink: each piece an IDAT. */
static rt_status idat_put(void *ud, const unsigned char *data, size_t n)
{
    return chunk_put(ud, "IDAT", data, n);
}

/* The signature and every chunk before the image data. */
static rt_status header_put(png_writer *w, const rt_image *img, rt_encoding enc, rt_png_depth depth)
{
    static const unsigned char signature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
    unsigned char ihdr[13], gama[4], srgb[1] = { 0 };
    const rt_image_place *pl = &img->place;
    char text[64];
    int n;
    bytes_put(w, signature, sizeof signature);
    be32(ihdr, (uint32_t)img->width);
    be32(ihdr + 4, (uint32_t)img->height);
    ihdr[8] = depth == RT_PNG_16BIT ? 16 : 8;
    ihdr[9] = 2; /* RGB */
    ihdr[10] = ihdr[11] = ihdr[12] = 0; /* deflate, adaptive filters, not interlaced */
    chunk_put(w, "IHDR", ihdr, sizeof ihdr);
    if (enc == RT_ENCODING_SRGB) {
        chunk_put(w, "sRGB", srgb, sizeof srgb);
    } else {
        be32(gama, 100000);
        chunk_put(w, "gAMA", gama, sizeof gama);
    }
    if (pl->full_width != 0) {
        /* keyword, NUL, text */
        n = snprintf(text, sizeof text, "raytrace%ccrop %d %d of %d %d", 0, pl->x, pl->y, pl->full_width, pl->full_height);
        chunk_put(w, "tEXt", (const unsigned char *)text, (size_t)n);
    }
    return w->status;
}

/* ---- rows ---- */

static unsigned absolute(int v)
{
    return (unsigned)(v < 0 ? -v : v);
}

/* The Paeth predictor of a byte from its left (a), upper (b) and upper
 * left (c) neighbours. */
static unsigned char paeth(unsigned char a, unsigned char b, unsigned char c)
{
    int p = a + b - c;
    unsigned pa = absolute(p - a), pb = absolute(p - b), pc = absolute(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/* What filter type t predicts for byte i of the row. */
static unsigned char predict(const png_writer *w, int t, size_t i)
{
    unsigned char a = i >= (size_t)w->bpp ? w->cur[i - (size_t)w->bpp] : 0, b = w->up[i];
    unsigned char c = i >= (size_t)w->bpp ? w->up[i - (size_t)w->bpp] : 0;
    switch (t) {
    case FILTER_SUB: return a;
    case FILTER_UP: return b;
    case FILTER_AVERAGE: return (unsigned char)((a + b) >> 1);
    case FILTER_PAETH: return paeth(a, b, c);
    default: return 0;
    }
}

/* Filters the full current row with the type whose bytes, taken as signed,
 * have the smallest sum of absolute values, and compresses it. */
static rt_status row_done(png_writer *w)
{
    unsigned long sum[FILTERS];
    unsigned char *swap;
    size_t i;
    int t, best = FILTER_NONE;
    memset(sum, 0, sizeof sum);
    for (i = 0; i < w->row_bytes; i++)
        for (t = 0; t < FILTERS; t++) {
            unsigned char v = (unsigned char)(w->cur[i] - predict(w, t, i));
            sum[t] += v < 128 ? v : 256u - v;
        }
    for (t = 1; t < FILTERS; t++)
        if (sum[t] < sum[best])
            best = t;
    w->out[0] = (unsigned char)best;
    for (i = 0; i < w->row_bytes; i++)
        w->out[i + 1] = (unsigned char)(w->cur[i] - predict(w, best, i));
    swap = w->up;
    w->up = w->cur;
    w->cur = swap;
    w->fill = 0;
    return rti_deflate_write(w->z, w->out, w->row_bytes + 1);
}

/* rti_image_codes' callback: 8-bit codes into the row. */
static rt_status codes_take(void *ud, const unsigned char *codes, size_t n)
{
    png_writer *w = ud;
    memcpy(w->cur + w->fill, codes, n);
    w->fill += n;
    return w->fill == w->row_bytes ? row_done(w) : RT_OK;
}

/* round(65535 v) of v clamped to [0, 1]; NaN 0. */
static unsigned code16(float v)
{
    double x = v;
    if (!(x > 0))
        return 0;
    return x >= 1 ? 65535u : (unsigned)(x * 65535 + 0.5);
}

static rt_status rows16_put(png_writer *w, const rt_image *img)
{
    rt_status st = RT_OK;
    int y;
    for (y = 0; y < img->height && st == RT_OK; y++) {
        const float *p = rt_image_at(img, 0, y);
        size_t i;
        for (i = 0; i < 3 * (size_t)img->width; i++) {
            unsigned c = code16(p[i]);
            w->cur[2 * i] = (unsigned char)(c >> 8);
            w->cur[2 * i + 1] = (unsigned char)(c & 0xff);
        }
        st = row_done(w);
    }
    return st;
}

/* ---- the file ---- */

static bool arguments_valid(const rt_image *img, rt_encoding enc, rt_png_depth depth)
{
    if (!img || !img->pixels || img->width < 1 || img->height < 1 || !rti_image_place_valid(img))
        return false;
    if (depth == RT_PNG_16BIT)
        return enc == RT_ENCODING_LINEAR;
    return depth == RT_PNG_8BIT && (enc == RT_ENCODING_SRGB || enc == RT_ENCODING_LINEAR);
}

static rt_status writer_open(png_writer *w, const rt_image *img, FILE *f, rt_png_depth depth)
{
    rt_status st;
    memset(w, 0, sizeof *w);
    w->f = f;
    w->alloc = rti_allocator_resolve(&img->alloc);
    w->bpp = depth == RT_PNG_16BIT ? 6 : 3;
    w->row_bytes = (size_t)w->bpp * (size_t)img->width;
    crc_init(w->crc);
    w->mem = rti_mem_alloc(&w->alloc, 3 * (w->row_bytes + 1));
    if (!w->mem)
        return RT_ERR_NO_MEMORY;
    w->cur = w->mem;
    w->up = w->cur + w->row_bytes + 1;
    w->out = w->up + w->row_bytes + 1;
    memset(w->up, 0, w->row_bytes);
    if ((st = rti_deflate_open(&w->z, &w->alloc, idat_put, w)) != RT_OK)
        rti_mem_free(&w->alloc, w->mem, 3 * (w->row_bytes + 1));
    return st;
}

static void writer_close(png_writer *w)
{
    rti_deflate_close(w->z);
    rti_mem_free(&w->alloc, w->mem, 3 * (w->row_bytes + 1));
}

rt_status rt_image_write_png_stream(const rt_image *img, FILE *f, rt_encoding enc, rt_png_depth depth)
{
    png_writer w;
    rt_status st;
    if (!f || !arguments_valid(img, enc, depth))
        return RT_ERR_INVALID_ARGUMENT;
    if ((st = writer_open(&w, img, f, depth)) != RT_OK)
        return st;
    st = header_put(&w, img, enc, depth);
    if (st == RT_OK)
        st = depth == RT_PNG_16BIT ? rows16_put(&w, img) : rti_image_codes(img, enc, codes_take, &w);
    if (st == RT_OK)
        st = rti_deflate_finish(w.z);
    if (st == RT_OK)
        st = chunk_put(&w, "IEND", NULL, 0);
    writer_close(&w);
    return st;
}

/* How the path writer passes its settings to the stream writer. */
typedef struct png_settings {
    rt_encoding enc;
    rt_png_depth depth;
} png_settings;

static rt_status png_writer_of(const rt_image *img, FILE *f, const void *how)
{
    const png_settings *s = how;
    return rt_image_write_png_stream(img, f, s->enc, s->depth);
}

rt_status rt_image_write_png(const rt_image *img, const char *path, rt_encoding enc, rt_png_depth depth)
{
    png_settings s;
    if (!arguments_valid(img, enc, depth))
        return RT_ERR_INVALID_ARGUMENT;
    s.enc = enc;
    s.depth = depth;
    return rti_image_write_file(img, path, png_writer_of, &s);
}
