/* Tests of the PNG writer, read back by a checker of this file's own: its
 * CRC-32 and Adler-32 (checked on their standard check values), a parser
 * of the chunks and an inflater of deflate's three block kinds, which
 * refuses incomplete or over-full Huffman codes, so every byte of a file is
 * accounted for. The pictures: a tiny asymmetric 3 x 2 one (every channel
 * distinct, so flips and channel swaps show), noise, flat and smooth ones
 * large enough to fill many 64 KiB IDATs and move the 32 KiB window, and
 * tiles. Temporary files go to $BUILD (set by make test) or ".". */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#include "counting.h"
#define TEMP_FILE_PREFIX "test_png"
#include "temp_files.h"
#include "coded_image.h"

/* ---- helpers ---- */

/* The whole of f from its start, in a malloc'd buffer (NULL on failure). */
static unsigned char *stream_read(FILE *f, size_t *size)
{
    unsigned char *buf = NULL;
    size_t cap = 0;
    *size = 0;
    rewind(f);
    for (;;) {
        if (*size == cap) {
            unsigned char *nb = realloc(buf, cap = cap ? 2 * cap : 65536);
            if (!nb) {
                free(buf);
                return NULL;
            }
            buf = nb;
        }
        *size += fread(buf + *size, 1, cap - *size, f);
        if (*size < cap)
            return buf;
    }
}

static unsigned char *file_read(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    unsigned char *buf;
    if (!f)
        return NULL;
    buf = stream_read(f, size);
    fclose(f);
    return buf;
}

/* rt_image_write_png_stream's bytes (NULL if it did not return RT_OK). */
static unsigned char *png_bytes(const rt_image *img, rt_encoding enc, rt_png_depth depth, size_t *size)
{
    FILE *f = tmpfile();
    unsigned char *buf = NULL;
    rt_status st;
    if (!f)
        return NULL;
    st = rt_image_write_png_stream(img, f, enc, depth);
    CHECK_STATUS(st, RT_OK);
    if (st == RT_OK)
        buf = stream_read(f, size);
    fclose(f);
    return buf;
}

static uint32_t be32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* A fixed-seed generator (xorshift32) for noise. */
static uint32_t next_random(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

/* ---- the checker's checksums ---- */

static uint32_t crc32_of(const unsigned char *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    int k;
    while (n--)
        for (c ^= *p++, k = 0; k < 8; k++)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    return c ^ 0xffffffffu;
}

static uint32_t adler32_of(const unsigned char *p, size_t n)
{
    uint32_t a = 1, b = 0;
    while (n--) {
        a = (a + *p++) % 65521;
        b = (b + a) % 65521;
    }
    return b << 16 | a;
}

/* ---- the checker's inflater (RFC 1950, 1951) ---- */

typedef struct inflater {
    const unsigned char *in;
    size_t in_len, in_pos;
    uint32_t bitbuf;
    int bitcount;
    unsigned char *out;
    size_t out_len, out_cap;
    long blocks[3];   /* stored, fixed, dynamic */
    int longest_dist; /* the farthest match */
    long matches;
    bool bad;
} inflater;

/* A canonical code as counts per length and symbols in code order. */
typedef struct huff {
    short count[16];
    short sym[288];
} huff;

static int bits_get(inflater *s, int n)
{
    int v;
    while (s->bitcount < n) {
        if (s->in_pos >= s->in_len) {
            s->bad = true;
            return 0;
        }
        s->bitbuf |= (uint32_t)s->in[s->in_pos++] << s->bitcount;
        s->bitcount += 8;
    }
    v = (int)(s->bitbuf & ((1u << n) - 1));
    s->bitbuf >>= n;
    s->bitcount -= n;
    return v;
}

/* False unless the lengths make a complete prefix code (deflate's writer
 * should never send an incomplete one: it gives a lone symbol a partner). */
static bool huff_build(huff *h, const unsigned char *len, int n)
{
    short offs[16];
    int i, left = 1;
    memset(h->count, 0, sizeof h->count);
    for (i = 0; i < n; i++)
        h->count[len[i]]++;
    for (i = 1; i < 16; i++) {
        left = 2 * left - h->count[i];
        if (left < 0)
            return false;
    }
    for (offs[1] = 0, i = 1; i < 15; i++)
        offs[i + 1] = (short)(offs[i] + h->count[i]);
    for (i = 0; i < n; i++)
        if (len[i])
            h->sym[offs[len[i]]++] = (short)i;
    return left == 0;
}

/* The next symbol: the code read a bit at a time, compared with the first
 * code of each length. */
static int huff_decode(inflater *s, const huff *h)
{
    int len, code = 0, first = 0, index = 0;
    for (len = 1; len < 16; len++) {
        int count = h->count[len];
        code |= bits_get(s, 1);
        if (code - first < count)
            return h->sym[index + code - first];
        index += count;
        first = (first + count) << 1;
        code <<= 1;
    }
    s->bad = true;
    return 0;
}

static void out_put(inflater *s, unsigned char c)
{
    if (s->out_len == s->out_cap) {
        s->bad = true;
        return;
    }
    s->out[s->out_len++] = c;
}

static const short len_base[29] = { 3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                    31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258 };
static const short len_extra[29] = { 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0 };
static const short dist_base[30] = { 1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,    49,    65,    97,    129,
                                     193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577 };
static const short dist_extra[30] = { 0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13 };

static void codes_inflate(inflater *s, const huff *lc, const huff *dc)
{
    for (;;) {
        int sym = huff_decode(s, lc), len, dist;
        if (s->bad || sym == 256)
            return;
        if (sym < 256) {
            out_put(s, (unsigned char)sym);
            continue;
        }
        if ((sym -= 257) >= 29 || s->bad)
            break;
        len = len_base[sym] + bits_get(s, len_extra[sym]);
        sym = huff_decode(s, dc);
        if (sym >= 30 || s->bad)
            break;
        dist = dist_base[sym] + bits_get(s, dist_extra[sym]);
        if ((size_t)dist > s->out_len)
            break;
        s->longest_dist = dist > s->longest_dist ? dist : s->longest_dist;
        s->matches++;
        while (len--)
            out_put(s, s->out[s->out_len - (size_t)dist]);
    }
    s->bad = true;
}

static void dynamic_inflate(inflater *s)
{
    static const unsigned char order[19] = { 16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15 };
    unsigned char len[320];
    huff lc, dc;
    int nlen = bits_get(s, 5) + 257, ndist = bits_get(s, 5) + 1, ncode = bits_get(s, 4) + 4, i;
    memset(len, 0, sizeof len);
    for (i = 0; i < ncode; i++)
        len[order[i]] = (unsigned char)bits_get(s, 3);
    if (nlen > 286 || ndist > 30 || !huff_build(&lc, len, 19)) {
        s->bad = true;
        return;
    }
    for (i = 0; i < nlen + ndist && !s->bad;) {
        int sym = huff_decode(s, &lc), rep = 0, v = 0;
        if (sym < 16) {
            len[i++] = (unsigned char)sym;
            continue;
        }
        if (sym == 16) {
            if (i == 0)
                break;
            v = len[i - 1];
            rep = 3 + bits_get(s, 2);
        } else {
            rep = sym == 17 ? 3 + bits_get(s, 3) : 11 + bits_get(s, 7);
        }
        if (i + rep > nlen + ndist)
            break;
        while (rep--)
            len[i++] = (unsigned char)v;
    }
    if (i != nlen + ndist || !huff_build(&lc, len, nlen) || !huff_build(&dc, len + nlen, ndist) || s->bad) {
        s->bad = true;
        return;
    }
    codes_inflate(s, &lc, &dc);
}

/* Inflates a zlib stream of out_cap bytes; false if it is not exactly one
 * well-formed stream whose Adler-32 matches. */
static bool zlib_inflate(inflater *s, const unsigned char *in, size_t n, unsigned char *out, size_t out_cap)
{
    int last = 0;
    memset(s, 0, sizeof *s);
    s->in = in, s->in_len = n, s->out = out, s->out_cap = out_cap;
    if (n < 6 || (in[0] & 0x0f) != 8 || (in[0] >> 4) > 7 || (in[0] * 256 + in[1]) % 31 != 0 || (in[1] & 0x20))
        return false;
    s->in_pos = 2;
    while (!last && !s->bad) {
        int type;
        last = bits_get(s, 1);
        type = bits_get(s, 2);
        if (type == 0) {
            size_t k;
            s->bitbuf = 0, s->bitcount = 0; /* to the byte boundary */
            if (s->in_pos + 4 > n || (in[s->in_pos] | in[s->in_pos + 1] << 8) != (~(in[s->in_pos + 2] | in[s->in_pos + 3] << 8) & 0xffff)) {
                s->bad = true;
                break;
            }
            k = (size_t)(in[s->in_pos] | in[s->in_pos + 1] << 8);
            s->in_pos += 4;
            if (s->in_pos + k > n)
                s->bad = true;
            while (k-- && !s->bad)
                out_put(s, in[s->in_pos++]);
        } else if (type == 1) {
            unsigned char len[320];
            huff lc, dc;
            int i;
            for (i = 0; i < 288; i++)
                len[i] = (unsigned char)(i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8);
            huff_build(&lc, len, 288);
            memset(len, 5, 30);
            huff_build(&dc, len, 30); /* 30 of 32 codes: incomplete, as the RFC has it */
            codes_inflate(s, &lc, &dc);
        } else if (type == 2) {
            dynamic_inflate(s);
        } else {
            s->bad = true;
        }
        if (type < 3)
            s->blocks[type]++;
    }
    s->bitbuf = 0, s->bitcount = 0;
    return !s->bad && s->in_pos + 4 == n && be32(in + s->in_pos) == adler32_of(out, s->out_len);
}

/* ---- the checker's PNG reader ---- */

typedef struct png_file {
    int width, height, depth, color;
    long idats;
    size_t idat_max, idat_last; /* the largest IDAT, and the last one */
    unsigned char *idat;        /* the zlib stream, IDATs joined */
    size_t idat_len;
    int srgb;       /* the sRGB chunk's intent, or -1 */
    long gama;      /* the gAMA chunk's value, or -1 */
    char text[128]; /* the tEXt chunk: keyword, '=', text */
    bool chunks_ok; /* every CRC right, IHDR first, IEND last and empty */
    uint32_t iend_crc;
    unsigned char *pixels; /* the rows unfiltered, without filter bytes */
    int filters_used;      /* a bit for each filter type seen */
    inflater z;
} png_file;

static void png_free(png_file *p)
{
    free(p->idat);
    free(p->pixels);
}

/* Parses, inflates and unfilters a PNG file; false (with a message) if
 * anything is amiss. */
static bool png_parse(const unsigned char *d, size_t n, png_file *p)
{
    static const unsigned char sig[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
    size_t at = 8, row, raw, y, i;
    unsigned char *flat;
    int bpp;
    memset(p, 0, sizeof *p);
    p->srgb = -1, p->gama = -1;
    p->chunks_ok = true;
    if (n < 8 || memcmp(d, sig, 8) != 0)
        return false;
    while (at + 12 <= n) {
        size_t len = be32(d + at);
        const unsigned char *type = d + at + 4, *data = d + at + 8;
        if (len > n - at - 12)
            return false;
        if (be32(data + len) != crc32_of(type, len + 4))
            p->chunks_ok = false;
        if (at == 8 && (memcmp(type, "IHDR", 4) != 0 || len != 13))
            p->chunks_ok = false;
        if (memcmp(type, "IHDR", 4) == 0 && len == 13) {
            p->width = (int)be32(data);
            p->height = (int)be32(data + 4);
            p->depth = data[8];
            p->color = data[9];
            if (data[10] || data[11] || data[12])
                p->chunks_ok = false;
        } else if (memcmp(type, "IDAT", 4) == 0) {
            unsigned char *nb = realloc(p->idat, p->idat_len + len + 1);
            if (!nb)
                return false;
            p->idat = nb;
            memcpy(p->idat + p->idat_len, data, len);
            p->idat_len += len;
            p->idats++;
            p->idat_max = len > p->idat_max ? len : p->idat_max;
            p->idat_last = len;
        } else if (memcmp(type, "sRGB", 4) == 0 && len == 1) {
            p->srgb = data[0];
        } else if (memcmp(type, "gAMA", 4) == 0 && len == 4) {
            p->gama = (long)be32(data);
        } else if (memcmp(type, "tEXt", 4) == 0 && len < sizeof p->text) {
            for (i = 0; i < len; i++)
                p->text[i] = data[i] ? (char)data[i] : '=';
        } else if (memcmp(type, "IEND", 4) == 0) {
            p->iend_crc = be32(data + len);
            if (len != 0 || at + 12 != n)
                p->chunks_ok = false;
        }
        at += 12 + len;
    }
    if (at != n || !p->chunks_ok || p->color != 2 || (p->depth != 8 && p->depth != 16) || p->width < 1 || p->height < 1)
        return false;
    bpp = 3 * p->depth / 8;
    row = (size_t)bpp * (size_t)p->width;
    raw = (row + 1) * (size_t)p->height;
    flat = malloc(raw + 1);
    p->pixels = malloc(row * (size_t)p->height);
    if (!flat || !p->pixels || !zlib_inflate(&p->z, p->idat, p->idat_len, flat, raw) || p->z.out_len != raw) {
        printf("  the image data does not inflate to %lu bytes\n", (unsigned long)raw);
        free(flat);
        return false;
    }
    for (y = 0; y < (size_t)p->height; y++) {
        const unsigned char *f = flat + y * (row + 1) + 1;
        unsigned char *o = p->pixels + y * row, *up = y ? o - row : NULL;
        int t = f[-1];
        p->filters_used |= 1 << t;
        for (i = 0; i < row && t <= 4; i++) {
            int a = i >= (size_t)bpp ? o[i - (size_t)bpp] : 0, b = up ? up[i] : 0;
            int c = up && i >= (size_t)bpp ? up[i - (size_t)bpp] : 0, pr = a + b - c;
            int pa = abs(pr - a), pb = abs(pr - b), pc = abs(pr - c);
            int pred = t == 0 ? 0 : t == 1 ? a : t == 2 ? b : t == 3 ? (a + b) / 2 : pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
            o[i] = (unsigned char)(f[i] + pred);
        }
        if (t > 4) {
            free(flat);
            return false;
        }
    }
    free(flat);
    return true;
}

/* Writes img and parses it back; false if either fails. */
static bool png_roundtrip(const rt_image *img, rt_encoding enc, rt_png_depth depth, png_file *p, size_t *size)
{
    size_t n = 0;
    unsigned char *d = png_bytes(img, enc, depth, &n);
    bool ok;
    memset(p, 0, sizeof *p);
    ok = d && png_parse(d, n, p);
    CHECK(ok);
    free(d);
    if (size)
        *size = n;
    return ok;
}

/* The 8-bit file holds rt_encode_8bit's code of every value. */
static bool png_codes_are(const png_file *p, const rt_image *img, rt_encoding enc)
{
    size_t i, n = 3 * (size_t)img->width * (size_t)img->height;
    for (i = 0; i < n; i++)
        if (p->pixels[i] != rt_encode_8bit(img->pixels[i], enc)) {
            printf("  value %lu: code %d in the file, %d from rt_encode_8bit\n", (unsigned long)i, p->pixels[i],
                   rt_encode_8bit(img->pixels[i], enc));
            return false;
        }
    return true;
}

/* ---- the checker checks out ---- */

static void test_checker_crc32_of_123456789_is_cbf43926(void)
{
    CHECK(crc32_of((const unsigned char *)"123456789", 9) == 0xcbf43926u);
    CHECK(crc32_of((const unsigned char *)"IEND", 4) == 0xae426082u);
}

static void test_checker_adler32_of_wikipedia_is_11e60398(void)
{
    CHECK(adler32_of((const unsigned char *)"Wikipedia", 9) == 0x11e60398u);
}

/* The inflater on streams of known bytes: zlib's output for "a" (one fixed
 * block) and a stored block by hand. */
static void test_checker_inflates_known_streams(void)
{
    static const unsigned char fixed_a[] = { 0x78, 0x9c, 0x4b, 0x04, 0x00, 0x00, 0x62, 0x00, 0x62 };
    static const unsigned char stored_abc[] = { 0x78, 0x01, 0x01, 0x03, 0x00, 0xfc, 0xff, 'a', 'b', 'c',
                                                0x02, 0x4d, 0x01, 0x27 };
    unsigned char out[8];
    inflater s;
    CHECK(zlib_inflate(&s, fixed_a, sizeof fixed_a, out, sizeof out) && s.out_len == 1 && out[0] == 'a');
    CHECK(s.blocks[1] == 1);
    CHECK(zlib_inflate(&s, stored_abc, sizeof stored_abc, out, sizeof out) && s.out_len == 3 &&
          memcmp(out, "abc", 3) == 0 && s.blocks[0] == 1);
    /* a wrong Adler-32 is refused */
    {
        unsigned char bad[sizeof stored_abc];
        memcpy(bad, stored_abc, sizeof bad);
        bad[sizeof bad - 1] ^= 1;
        CHECK(!zlib_inflate(&s, bad, sizeof bad, out, sizeof out));
    }
}

/* ---- layout ---- */

static void test_png_is_signature_ihdr_colour_chunk_idat_iend(void)
{
    rt_image img;
    unsigned char *d;
    size_t n = 0;
    if (!make_coded_image(&img))
        return;
    d = png_bytes(&img, RT_ENCODING_LINEAR, RT_PNG_8BIT, &n);
    CHECK(d && n > 8 + 25 + 16 + 12 + 12);
    if (d && n > 8 + 25 + 16 + 12 + 12) {
        static const unsigned char head[] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H',
                                              'D', 'R', 0, 0, 0, 3, 0, 0, 0, 2, 8, 2, 0, 0, 0 };
        static const unsigned char iend[] = { 0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82 };
        CHECK(memcmp(d, head, sizeof head) == 0);
        CHECK(be32(d + 29) == crc32_of(d + 12, 17));
        /* gAMA right after IHDR, IDAT after it, IEND last */
        CHECK(memcmp(d + 33, "\0\0\0\4gAMA", 8) == 0 && be32(d + 41) == 100000);
        CHECK(memcmp(d + 53, "IDAT", 4) == 0);
        CHECK(memcmp(d + n - 12, iend, 12) == 0);
    }
    free(d);
    rt_image_free(&img);
}

static void test_png_8bit_holds_the_ppm_codes_in_both_encodings(void)
{
    rt_image img;
    png_file p;
    int x, y, c;
    if (!make_coded_image(&img))
        return;
    if (png_roundtrip(&img, RT_ENCODING_LINEAR, RT_PNG_8BIT, &p, NULL)) {
        CHECK(p.width == 3 && p.height == 2 && p.depth == 8);
        for (y = 0; y < 2; y++)
            for (x = 0; x < 3; x++)
                for (c = 0; c < 3; c++)
                    CHECK(p.pixels[3 * (3 * y + x) + c] == code_at(x, y, c));
        CHECK(p.srgb == -1 && p.gama == 100000);
    }
    png_free(&p);
    if (png_roundtrip(&img, RT_ENCODING_SRGB, RT_PNG_8BIT, &p, NULL)) {
        CHECK(png_codes_are(&p, &img, RT_ENCODING_SRGB));
        CHECK(p.srgb == 0 && p.gama == -1);
    }
    png_free(&p);
    rt_image_free(&img);
}

/* 600 x 400 of noisy values over [-0.1, 1.1], NaN and infinities: the
 * sRGB table path of the PPM writer, byte for byte. */
static void test_png_8bit_equals_the_ppm_raster_on_noise(void)
{
    rt_image img;
    png_file p;
    FILE *f = tmpfile();
    unsigned char *ppm = NULL;
    size_t i, n = 0, raster = 3 * 600 * 400;
    uint32_t seed = 12345;
    volatile float zero = 0;
    CHECK_STATUS(rt_image_create(&img, 600, 400, NULL), RT_OK);
    if (!img.pixels || !f) {
        if (f)
            fclose(f);
        rt_image_free(&img);
        return;
    }
    for (i = 0; i < raster; i++)
        img.pixels[i] = (float)((next_random(&seed) >> 8) / 16777216.0 * 1.2 - 0.1);
    img.pixels[7] = zero / zero;
    img.pixels[8] = 1 / zero;
    img.pixels[9] = -1 / zero;
    CHECK_STATUS(rt_image_write_ppm_stream(&img, f, RT_ENCODING_SRGB), RT_OK);
    ppm = stream_read(f, &n);
    fclose(f);
    CHECK(ppm && n == 15 + raster);
    if (ppm && n == 15 + raster && png_roundtrip(&img, RT_ENCODING_SRGB, RT_PNG_8BIT, &p, NULL))
        CHECK(memcmp(p.pixels, ppm + 15, raster) == 0);
    png_free(&p);
    free(ppm);
    rt_image_free(&img);
}

static void test_png_16bit_is_round_65535_v_big_endian_and_linear(void)
{
    static const float v[6] = { 0.5f, 1.0f / 65535, 0.25f, 1.5f, -0.5f, 0.999999f };
    static const unsigned codes[6] = { 32768, 1, 16384, 65535, 0, 65535 };
    volatile float zero = 0;
    rt_image img;
    png_file p;
    int i;
    CHECK_STATUS(rt_image_create(&img, 3, 3, NULL), RT_OK);
    if (!img.pixels)
        return;
    for (i = 0; i < 6; i++)
        img.pixels[i] = v[i];
    img.pixels[6] = zero / zero;
    img.pixels[7] = 1 / zero;
    img.pixels[8] = 0.999992f; /* 65534.48: 65534 */
    for (i = 9; i < 27; i++)
        img.pixels[i] = (float)(i * 1000 / 65535.0);
    if (png_roundtrip(&img, RT_ENCODING_LINEAR, RT_PNG_16BIT, &p, NULL)) {
        CHECK(p.depth == 16 && p.width == 3 && p.height == 3);
        for (i = 0; i < 6; i++)
            CHECK(p.pixels[2 * i] == codes[i] >> 8 && p.pixels[2 * i + 1] == (codes[i] & 0xff));
        CHECK(p.pixels[12] == 0 && p.pixels[13] == 0);       /* NaN */
        CHECK(p.pixels[14] == 0xff && p.pixels[15] == 0xff); /* +inf */
        CHECK(p.pixels[16] == 0xff && p.pixels[17] == 0xfe);
        for (i = 9; i < 27; i++)
            CHECK((p.pixels[2 * i] << 8 | p.pixels[2 * i + 1]) == i * 1000);
        CHECK(p.gama == 100000 && p.srgb == -1);
    }
    png_free(&p);
    rt_image_free(&img);
}

static void test_png_of_a_tile_records_its_place_in_a_text_chunk(void)
{
    rt_image img;
    png_file p;
    if (!make_coded_image(&img))
        return;
    img.place.x = 5, img.place.y = 7, img.place.full_width = 40, img.place.full_height = 9;
    if (png_roundtrip(&img, RT_ENCODING_SRGB, RT_PNG_8BIT, &p, NULL))
        CHECK(strcmp(p.text, "raytrace=crop 5 7 of 40 9") == 0);
    png_free(&p);
    memset(&img.place, 0, sizeof img.place);
    if (png_roundtrip(&img, RT_ENCODING_SRGB, RT_PNG_8BIT, &p, NULL))
        CHECK(p.text[0] == '\0');
    png_free(&p);
    rt_image_free(&img);
}

/* ---- compression ---- */

/* A 1 x 1 image is one fixed-code block: 4 bytes are too few for a
 * dynamic header to pay. */
static void test_png_of_one_pixel_is_one_fixed_block(void)
{
    rt_image img;
    png_file p;
    CHECK_STATUS(rt_image_create(&img, 1, 1, NULL), RT_OK);
    if (!img.pixels)
        return;
    img.pixels[0] = 0.2f;
    if (png_roundtrip(&img, RT_ENCODING_LINEAR, RT_PNG_8BIT, &p, NULL)) {
        CHECK(p.z.blocks[0] == 0 && p.z.blocks[1] == 1 && p.z.blocks[2] == 0);
        CHECK(p.pixels[0] == 51 && p.pixels[1] == 0 && p.pixels[2] == 0);
    }
    png_free(&p);
    rt_image_free(&img);
}

/* Noise does not compress: stored blocks, a few bytes each beyond the
 * data; the IDATs are 64 KiB but the last. */
static void test_png_of_noise_is_stored_blocks_in_64k_idats(void)
{
    rt_image img;
    png_file p;
    size_t i, raw = (6 * 512 + 1) * 300, n = 0;
    uint32_t seed = 99;
    CHECK_STATUS(rt_image_create(&img, 512, 300, NULL), RT_OK);
    if (!img.pixels)
        return;
    for (i = 0; i < 3 * 512 * 300; i++)
        img.pixels[i] = (float)((next_random(&seed) & 0xffff) / 65535.0);
    if (png_roundtrip(&img, RT_ENCODING_LINEAR, RT_PNG_16BIT, &p, &n)) {
        CHECK(p.z.blocks[0] > 0);
        CHECK(p.idat_len <= raw + raw / 16384 * 5 + 64);
        CHECK(p.idats == (long)((p.idat_len + 65535) / 65536));
        CHECK(p.idat_max == 65536 && p.idat_last == p.idat_len - 65536 * (size_t)(p.idats - 1));
        for (i = 0; i < 3 * 512 * 300; i++)
            if ((unsigned)(p.pixels[2 * i] << 8 | p.pixels[2 * i + 1]) != (unsigned)lrint(img.pixels[i] * 65535.0))
                break;
        CHECK(i == 3 * 512 * 300);
    }
    png_free(&p);
    rt_image_free(&img);
}

/* A flat 1024 x 1024 image: long matches, far under 1% of the raw size
 * (3 MiB through the window many times over). */
static void test_png_of_a_flat_image_is_far_smaller_than_raw(void)
{
    rt_image img;
    png_file p;
    size_t i;
    CHECK_STATUS(rt_image_create(&img, 1024, 1024, NULL), RT_OK);
    if (!img.pixels)
        return;
    for (i = 0; i < 3 * 1024 * 1024; i++)
        img.pixels[i] = i % 3 == 0 ? 0.25f : i % 3 == 1 ? 0.5f : 0.75f;
    if (png_roundtrip(&img, RT_ENCODING_SRGB, RT_PNG_8BIT, &p, NULL)) {
        CHECK(p.idat_len < 3 * 1024 * 1024 / 100);
        CHECK(p.z.matches > 0 && p.z.blocks[0] == 0);
        CHECK(png_codes_are(&p, &img, RT_ENCODING_SRGB));
    }
    png_free(&p);
    rt_image_free(&img);
}

/* Rows repeating with a period of three rows of noise (2400 bytes each):
 * matches reach back two rows, beyond 4 KiB, and the data halves at least;
 * a smooth picture uses dynamic codes and the predicting filters. */
static void test_png_finds_far_matches_and_uses_dynamic_codes_and_filters(void)
{
    rt_image img;
    png_file p;
    int x, y, c;
    uint32_t seed = 7;
    CHECK_STATUS(rt_image_create(&img, 800, 90, NULL), RT_OK);
    if (!img.pixels)
        return;
    for (y = 0; y < 3; y++)
        for (x = 0; x < 800 * 3; x++)
            img.pixels[y * 2400 + x] = (float)((next_random(&seed) & 0xff) / 255.0);
    for (y = 3; y < 90; y++)
        memcpy(rt_image_at(&img, 0, y), rt_image_at(&img, 0, y - 3), 2400 * sizeof(float));
    if (png_roundtrip(&img, RT_ENCODING_LINEAR, RT_PNG_8BIT, &p, NULL)) {
        CHECK(p.z.longest_dist > 4096);
        CHECK(p.idat_len < 2401 * 90 / 2);
        CHECK(png_codes_are(&p, &img, RT_ENCODING_LINEAR));
    }
    png_free(&p);
    for (y = 0; y < 90; y++)
        for (x = 0; x < 800; x++)
            for (c = 0; c < 3; c++)
                rt_image_at(&img, x, y)[c] = (float)(0.5 + 0.4 * sin(x * 0.01 * (c + 1)) * cos(y * 0.05));
    if (png_roundtrip(&img, RT_ENCODING_SRGB, RT_PNG_8BIT, &p, NULL)) {
        CHECK(p.z.blocks[2] > 0);
        CHECK(p.filters_used & ~1);
        CHECK(png_codes_are(&p, &img, RT_ENCODING_SRGB));
    }
    png_free(&p);
    rt_image_free(&img);
}

/* ---- memory ---- */

/* Memory beside the image stays under 1 MiB for a 2048 x 1024 16-bit image
 * (12 MiB of samples) and all of it is returned. */
static void test_png_writes_a_large_image_in_bounded_memory(void)
{
    counting pk;
    rt_allocator a = counting_allocator(&pk);
    rt_image img;
    png_file p;
    long long image_bytes = 2048LL * 1024 * 3 * 4;
    size_t i;
    CHECK_STATUS(rt_image_create(&img, 2048, 1024, &a), RT_OK);
    if (!img.pixels)
        return;
    for (i = 0; i < 3 * 2048 * 1024; i++)
        img.pixels[i] = (float)((i % 3000) / 3000.0);
    if (png_roundtrip(&img, RT_ENCODING_LINEAR, RT_PNG_16BIT, &p, NULL))
        CHECK(p.idats > 1 && p.width == 2048 && p.height == 1024);
    CHECK(pk.most - image_bytes < 1024 * 1024);
    CHECK(pk.bytes == image_bytes);
    png_free(&p);
    rt_image_free(&img);
    CHECK(pk.bytes == 0);
}

static void test_png_reports_each_failed_allocation_and_leaks_nothing(void)
{
    counting c;
    rt_allocator a = counting_allocator(&c);
    rt_image img;
    long k;
    FILE *f;
    CHECK_STATUS(rt_image_create(&img, 3, 2, &a), RT_OK);
    if (!img.pixels)
        return;
    for (k = 1; k <= 3; k++) {
        f = tmpfile();
        if (!f)
            break;
        c.fail_at = c.allocations + k;
        CHECK_STATUS(rt_image_write_png_stream(&img, f, RT_ENCODING_SRGB, RT_PNG_8BIT),
                     k <= 2 ? RT_ERR_NO_MEMORY : RT_OK);
        CHECK(c.blocks == 1);
        fclose(f);
    }
    rt_image_free(&img);
    CHECK(c.blocks == 0 && c.bytes == 0);
}

/* ---- API ---- */

static void test_png_stream_and_path_writers_give_the_same_bytes(void)
{
    const char *path = temp_path("same.png");
    rt_image img;
    unsigned char *a = NULL, *b = NULL;
    size_t na = 0, nb = 0;
    if (!make_coded_image(&img))
        return;
    img.place.x = 1, img.place.full_width = 4, img.place.full_height = 2;
    CHECK_STATUS(rt_image_write_png(&img, path, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_OK);
    a = file_read(path, &na);
    b = png_bytes(&img, RT_ENCODING_SRGB, RT_PNG_8BIT, &nb);
    CHECK(a && b && na == nb && memcmp(a, b, na) == 0);
    free(a);
    free(b);
    CHECK_STATUS(rt_image_write_png(&img, path, RT_ENCODING_LINEAR, RT_PNG_16BIT), RT_OK);
    a = file_read(path, &na);
    b = png_bytes(&img, RT_ENCODING_LINEAR, RT_PNG_16BIT, &nb);
    CHECK(a && b && na == nb && memcmp(a, b, na) == 0);
    free(a);
    free(b);
    remove(path);
    rt_image_free(&img);
}

static void test_png_refuses_bad_arguments_and_writes_nothing(void)
{
    const char *path = temp_path("bad.png");
    rt_image img, none;
    FILE *f = tmpfile();
    size_t n = 1;
    if (!make_coded_image(&img) || !f) {
        if (f)
            fclose(f);
        return;
    }
    memset(&none, 0, sizeof none);
    remove(path);
    CHECK_STATUS(rt_image_write_png(NULL, path, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png(&none, path, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png(&img, NULL, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png(&img, path, RT_ENCODING_SRGB, RT_PNG_16BIT), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png(&img, path, RT_ENCODING_LINEAR, (rt_png_depth)7), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png(&img, path, (rt_encoding)5, RT_PNG_8BIT), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png_stream(NULL, f, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png_stream(&img, NULL, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png_stream(&img, f, RT_ENCODING_SRGB, RT_PNG_16BIT), RT_ERR_INVALID_ARGUMENT);
    /* a place the 3 x 2 image does not fit: beyond its full image, negative */
    img.place.x = 2, img.place.full_width = 4, img.place.full_height = 2;
    CHECK_STATUS(rt_image_write_png(&img, path, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_png_stream(&img, f, RT_ENCODING_LINEAR, RT_PNG_16BIT), RT_ERR_INVALID_ARGUMENT);
    img.place.x = -1;
    CHECK_STATUS(rt_image_write_png_stream(&img, f, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_INVALID_ARGUMENT);
    free(stream_read(f, &n));
    CHECK(n == 0);
    CHECK(!file_exists(path));
    fclose(f);
    rt_image_free(&img);
}

static void test_png_write_failures_are_io_errors_and_leave_no_file(void)
{
    const char *path = temp_path("no_such_dir/x.png"), *ro = temp_path("readonly.png");
    rt_image img;
    FILE *f;
    if (!make_coded_image(&img))
        return;
    CHECK_STATUS(rt_image_write_png(&img, path, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_IO);
    CHECK(!file_exists(path));
    /* a stream open for reading refuses every write */
    f = fopen(ro, "wb");
    if (f)
        fclose(f);
    f = fopen(ro, "rb");
    CHECK(f != NULL);
    if (f) {
        CHECK_STATUS(rt_image_write_png_stream(&img, f, RT_ENCODING_SRGB, RT_PNG_8BIT), RT_ERR_IO);
        fclose(f);
    }
    remove(ro);
    rt_image_free(&img);
}

int main(void)
{
    RUN(test_checker_crc32_of_123456789_is_cbf43926);
    RUN(test_checker_adler32_of_wikipedia_is_11e60398);
    RUN(test_checker_inflates_known_streams);
    RUN(test_png_is_signature_ihdr_colour_chunk_idat_iend);
    RUN(test_png_8bit_holds_the_ppm_codes_in_both_encodings);
    RUN(test_png_8bit_equals_the_ppm_raster_on_noise);
    RUN(test_png_16bit_is_round_65535_v_big_endian_and_linear);
    RUN(test_png_of_a_tile_records_its_place_in_a_text_chunk);
    RUN(test_png_of_one_pixel_is_one_fixed_block);
    RUN(test_png_of_noise_is_stored_blocks_in_64k_idats);
    RUN(test_png_of_a_flat_image_is_far_smaller_than_raw);
    RUN(test_png_finds_far_matches_and_uses_dynamic_codes_and_filters);
    RUN(test_png_writes_a_large_image_in_bounded_memory);
    RUN(test_png_reports_each_failed_allocation_and_leaks_nothing);
    RUN(test_png_stream_and_path_writers_give_the_same_bytes);
    RUN(test_png_refuses_bad_arguments_and_writes_nothing);
    RUN(test_png_write_failures_are_io_errors_and_leave_no_file);
    return check_summary("test_png");
}
