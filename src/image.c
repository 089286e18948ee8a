/* Float images, 8-bit encodings, PPM/PFM writing and reading, comparison. */
#include <limits.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include "alloc_internal.h"
#include "file_internal.h"
#include "image_internal.h"
#include "raytrace/image.h"
#include "raytrace/output.h"

static rt_status image_size_check(long width, long height)
{
    if (width < 1 || height < 1)
        return RT_ERR_INVALID_ARGUMENT;
    /* a quotient, not width * height, which overflows a 32-bit long */
    if (width > RT_IMAGE_MAX_SIDE || height > RT_IMAGE_MAX_SIDE || width > RT_IMAGE_MAX_PIXELS / height)
        return RT_ERR_TOO_LARGE;
    return RT_OK;
}

rt_status rti_image_alloc(rt_image *img, int width, int height, const rt_allocator *alloc)
{
    rt_status st = image_size_check(width, height);
    size_t n;
    memset(img, 0, sizeof *img);
    if (st != RT_OK)
        return st;
    n = (size_t)width * (size_t)height * 3;
    if (n > (size_t)-1 / sizeof(float))
        return RT_ERR_TOO_LARGE;
    img->alloc = rti_allocator_resolve(alloc);
    img->pixels = rti_mem_alloc(&img->alloc, n * sizeof(float));
    if (!img->pixels)
        return RT_ERR_NO_MEMORY;
    img->width = width;
    img->height = height;
    return RT_OK;
}

rt_status rt_image_create(rt_image *img, int width, int height, const rt_allocator *alloc)
{
    rt_status st = rti_image_alloc(img, width, height, alloc);
    if (st == RT_OK)
        memset(img->pixels, 0, (size_t)width * (size_t)height * 3 * sizeof(float));
    return st;
}

void rt_image_free(rt_image *img)
{
    if (img->pixels)
        rti_mem_free(&img->alloc, img->pixels, (size_t)img->width * (size_t)img->height * 3 * sizeof(float));
    img->pixels = NULL;
    img->width = img->height = 0;
}

/* ---- 8-bit encodings ---- */

/* The code of an encoded x in (0, 1), rounded to nearest. */
RTI_INLINE unsigned char code_of(double x)
{
    return (unsigned char)(x * 255 + 0.5);
}

/* rt_encode_8bit's linear code, without a branch (for a loop over a row). */
RTI_INLINE unsigned char linear_code(float v)
{
    double x = v;
    unsigned char c = code_of(x > 0 && x < 1 ? x : 0);
    return x >= 1 ? 255 : c;
}

unsigned char rt_encode_8bit(float v, rt_encoding enc)
{
    double x = v;
    if (enc != RT_ENCODING_SRGB)
        return linear_code(v);
    if (!(x > 0))
        return 0;
    if (x >= 1)
        return 255;
    return code_of(x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055);
}

/* The linear codes of n values. */
RTI_LANES static void linear_codes(const float *restrict v, size_t n, unsigned char *restrict out)
{
    size_t i;
    RTI_SIMD
    for (i = 0; i < n; i++)
        out[i] = linear_code(v[i]);
}

/* rt_encode_8bit by table for sRGB, whose pow costs some 150 instructions
 * a value (linear is a multiply, kept as it is). lo[k] is the smallest float
 * whose code is at least k (k = 1 .. 255), found by bisection over the bit
 * patterns of the floats in (0, 1], which order as the floats do; the code
 * of v is the number of lo[k] <= v, and the same byte as rt_encode_8bit
 * gives, since the encoding never decreases with v (tested over a dense
 * sweep and around every threshold). The bisection starts from a bracket of
 * a few dozen patterns around the curve's inverse (widened until it holds),
 * so the thresholds cost some 255 x 8 evaluations: one set per image.
 *
 * To find the code fast, the patterns from ENCODER_BASE (2^-13) up to 1
 * fall into buckets of 2^16 (1/128 of an octave). Entry b holds the code of
 * bucket b's smallest float (above bit 16) and the offset in the bucket of
 * the threshold above it (bits 0 to 16; 2^16 where it lies beyond). Where
 * no bucket holds two thresholds and lo[1] lies beyond bucket 0
 * (encoder_init checks), the code of a pattern u in (0, 1) is its entry's
 * code plus whether u's offset reaches the entry's, with u below the base
 * taken into bucket 0: a loop of integer operations and one table load,
 * which vectorises. */
#define ENCODER_SHIFT 16
#define ENCODER_BASE 0x39000000u /* 2^-13 */
#define ENCODER_ONE 0x3f800000u  /* 1 */
#define ENCODER_BUCKETS ((ENCODER_ONE - ENCODER_BASE) >> ENCODER_SHIFT)

typedef struct encoder {
    rt_encoding enc;
    bool one_step; /* no bucket holds two thresholds, and lo[1] is past bucket 0 */
    float lo[257]; /* sRGB; lo[0] unused, lo[256] beyond 1 */
    uint32_t entry[ENCODER_BUCKETS];
} encoder;

static float float_of_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static uint32_t bits_of_float(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

/* The bucket of a pattern u in (0, 1); patterns below the base in the first. */
RTI_INLINE uint32_t encoder_bucket(uint32_t u)
{
    return ((u > ENCODER_BASE ? u : ENCODER_BASE) - ENCODER_BASE) >> ENCODER_SHIFT;
}

/* The sRGB code of v in (0, 1), whatever the buckets hold: from the code
 * below v's bucket (0 below the base) up. */
static unsigned char encode_srgb(const encoder *e, float v)
{
    uint32_t u = bits_of_float(v);
    unsigned k = u < ENCODER_BASE ? 0 : e->entry[encoder_bucket(u)] >> (ENCODER_SHIFT + 1);
    while (v >= e->lo[k + 1])
        k++;
    return (unsigned char)k;
}

/* The sRGB curve's inverse: the linear value of an encoded x in [0, 1]. */
static double srgb_decode(double x)
{
    return x <= 0.04045 ? x / 12.92 : pow((x + 0.055) / 1.055, 2.4);
}

/* Near the bit pattern of the smallest float of sRGB code k: the curve's
 * inverse at the code's lower edge, (k - 1/2) / 255. */
static uint32_t guess_bits(int k)
{
    return bits_of_float((float)srgb_decode((k - 0.5) / 255));
}

static void encoder_init(encoder *e, rt_encoding enc)
{
    const uint32_t one = ENCODER_ONE; /* code 255 */
    uint32_t b;
    int k;
    e->enc = enc;
    if (enc != RT_ENCODING_SRGB)
        return;
    e->lo[0] = 0;
    e->lo[256] = 2;
    for (k = 1; k < 256; k++) {
        uint32_t lo, hi, guess = guess_bits(k), step = 16;
        /* a bracket code(lo) < k <= code(hi) around the guess, widened
         * until it holds (0 and 1 always do) */
        do {
            lo = guess > step ? guess - step : 0;
            hi = one - guess > step ? guess + step : one;
            step *= 2;
        } while ((lo > 0 && rt_encode_8bit(float_of_bits(lo), enc) >= k) ||
                 (hi < one && rt_encode_8bit(float_of_bits(hi), enc) < k));
        while (hi - lo > 1) {
            uint32_t mid = lo + (hi - lo) / 2;
            if (rt_encode_8bit(float_of_bits(mid), enc) >= k)
                hi = mid;
            else
                lo = mid;
        }
        e->lo[k] = float_of_bits(hi);
    }
    e->one_step = bits_of_float(e->lo[1]) >= ENCODER_BASE + (1u << ENCODER_SHIFT);
    for (b = 0, k = 0; b < ENCODER_BUCKETS; b++) {
        uint32_t first = ENCODER_BASE + (b << ENCODER_SHIFT), size = 1u << ENCODER_SHIFT, next;
        while (k < 255 && float_of_bits(first) >= e->lo[k + 1])
            k++;
        next = bits_of_float(e->lo[k + 1]) - first;
        e->entry[b] = (uint32_t)k << (ENCODER_SHIFT + 1) | (next < size ? next : size);
        if (k < 254 && bits_of_float(e->lo[k + 2]) - first < size)
            e->one_step = false;
    }
}

static unsigned char encode(const encoder *e, float v)
{
    if (e->enc != RT_ENCODING_SRGB || !(v > 0) || v >= 1)
        return rt_encode_8bit(v, e->enc);
    return encode_srgb(e, v);
}

/* The sRGB codes of n values by one step from the bucket's code. A pattern
 * u is in (0, 1) when u - 1 < 0x3f7fffff (one unsigned test leaves out 0,
 * -0, the negatives, 1 and beyond, and NaN); outside, 1 up to +infinity is
 * 255 and the rest 0, as in rt_encode_8bit. */
RTI_LANES static void srgb_codes(const encoder *e, const float *restrict v, size_t n, unsigned char *restrict out)
{
    const uint32_t *restrict entry = e->entry, low = (1u << ENCODER_SHIFT) - 1;
    size_t i;
    RTI_SIMD
    for (i = 0; i < n; i++) {
        uint32_t u, t, c;
        memcpy(&u, v + i, sizeof u);
        t = entry[(int)encoder_bucket(u < ENCODER_ONE ? u : ENCODER_ONE - 1)];
        c = (t >> (ENCODER_SHIFT + 1)) + ((u & low) >= (t & (2 * low + 1)));
        c = u - 1 < ENCODER_ONE - 1 ? c : u >= ENCODER_ONE && u <= 0x7f800000u ? 255 : 0;
        out[i] = (unsigned char)c;
    }
}

/* The codes of n values, as encode gives them (out restrict: bytes could
 * otherwise alias the encoder, whose tables would be read again each
 * value). */
static void encode_row(const encoder *e, const float *v, size_t n, unsigned char *restrict out)
{
    size_t i;
    if (e->enc != RT_ENCODING_SRGB)
        linear_codes(v, n, out);
    else if (e->one_step)
        srgb_codes(e, v, n, out);
    else
        for (i = 0; i < n; i++)
            out[i] = encode(e, v[i]);
}

float rt_decode_8bit(unsigned char c, rt_encoding enc)
{
    double x = c / 255.0;
    return (float)(enc == RT_ENCODING_SRGB ? srgb_decode(x) : x);
}

/* ---- writing ---- */

static rt_status put(FILE *f, const void *data, size_t n)
{
    return fwrite(data, 1, n, f) == n ? RT_OK : RT_ERR_IO;
}

/* A place's tile, width x height, inside its full image, within the
 * limits. */
static bool place_fits(const rt_image_place *pl, int width, int height)
{
    return pl->x >= 0 && pl->y >= 0 && pl->full_width >= 1 && pl->full_width <= RT_IMAGE_MAX_SIDE &&
           pl->full_height >= 1 && pl->full_height <= RT_IMAGE_MAX_SIDE && pl->x <= pl->full_width - width &&
           pl->y <= pl->full_height - height;
}

/* Not a tile: the place all zero. */
static bool place_none(const rt_image_place *pl)
{
    return pl->x == 0 && pl->y == 0 && pl->full_width == 0 && pl->full_height == 0;
}

bool rti_image_place_valid(const rt_image *img)
{
    return place_none(&img->place) || place_fits(&img->place, img->width, img->height);
}

/* The header's crop comment ("# raytrace crop X Y of FULLW FULLH"), or
 * nothing if the image is not a tile. */
#define PLACE_COMMENT "# raytrace crop"

static rt_status place_put(FILE *f, const rt_image *img)
{
    const rt_image_place *pl = &img->place;
    if (place_none(pl))
        return RT_OK;
    return fprintf(f, PLACE_COMMENT " %d %d of %d %d\n", pl->x, pl->y, pl->full_width, pl->full_height) < 0
               ? RT_ERR_IO
               : RT_OK;
}

rt_status rti_image_codes(const rt_image *img, rt_encoding enc, rti_image_codes_fn fn, void *ud)
{
    unsigned char row[3 * 1024];
    encoder e;
    int y, x0;
    rt_status st;
    encoder_init(&e, enc);
    for (y = 0; y < img->height; y++)
        for (x0 = 0; x0 < img->width; x0 += 1024) {
            int n = img->width - x0 < 1024 ? img->width - x0 : 1024;
            const float *p = rt_image_at(img, x0, y);
            encode_row(&e, p, 3 * (size_t)n, row);
            if ((st = fn(ud, row, (size_t)n * 3)) != RT_OK)
                return st;
        }
    return RT_OK;
}

static rt_status codes_put(void *f, const unsigned char *codes, size_t n)
{
    return put(f, codes, n);
}

rt_status rt_image_write_ppm_stream(const rt_image *img, FILE *f, rt_encoding enc)
{
    if (!rti_image_place_valid(img))
        return RT_ERR_INVALID_ARGUMENT;
    if (fputs("P6\n", f) < 0 || place_put(f, img) != RT_OK ||
        fprintf(f, "%d %d\n255\n", img->width, img->height) < 0)
        return RT_ERR_IO;
    return rti_image_codes(img, enc, codes_put, f);
}

/* IEEE single floats as little-endian bytes, whatever the host's order. */
static void float_to_le(float v, unsigned char *out)
{
    uint32_t u;
    memcpy(&u, &v, sizeof u);
    out[0] = (unsigned char)(u & 0xff);
    out[1] = (unsigned char)((u >> 8) & 0xff);
    out[2] = (unsigned char)((u >> 16) & 0xff);
    out[3] = (unsigned char)((u >> 24) & 0xff);
}

rt_status rt_image_write_pfm_stream(const rt_image *img, FILE *f)
{
    unsigned char buf[4 * 3 * 256];
    int y, x0, i;
    if (!rti_image_place_valid(img))
        return RT_ERR_INVALID_ARGUMENT;
    if (fputs("PF\n", f) < 0 || place_put(f, img) != RT_OK || fprintf(f, "%d %d\n-1.0\n", img->width, img->height) < 0)
        return RT_ERR_IO;
    for (y = img->height - 1; y >= 0; y--) /* PFM stores the bottom row first */
        for (x0 = 0; x0 < img->width; x0 += 256) {
            int n = img->width - x0 < 256 ? img->width - x0 : 256;
            const float *p = rt_image_at(img, x0, y);
            for (i = 0; i < 3 * n; i++)
                float_to_le(p[i], buf + (size_t)4 * (size_t)i);
            if (put(f, buf, (size_t)n * 12) != RT_OK)
                return RT_ERR_IO;
        }
    return RT_OK;
}

rt_status rti_image_write_file(const rt_image *img, const char *path, rti_image_writer write, const void *how)
{
    rt_output o;
    rt_status st;
    if (!img || !img->pixels || !path)
        return RT_ERR_INVALID_ARGUMENT;
    if ((st = rt_output_open(&o, path)) != RT_OK)
        return st;
    if ((st = write(img, o.file, how)) != RT_OK) {
        rt_output_discard(&o);
        return st;
    }
    return rt_output_commit(&o);
}

static rt_status ppm_writer(const rt_image *img, FILE *f, const void *how)
{
    return rt_image_write_ppm_stream(img, f, *(const rt_encoding *)how);
}

static rt_status pfm_writer(const rt_image *img, FILE *f, const void *how)
{
    (void)how;
    return rt_image_write_pfm_stream(img, f);
}

rt_status rt_image_write_ppm(const rt_image *img, const char *path, rt_encoding enc)
{
    return rti_image_write_file(img, path, ppm_writer, &enc);
}

rt_status rt_image_write_pfm(const rt_image *img, const char *path)
{
    return rti_image_write_file(img, path, pfm_writer, NULL);
}

/* ---- reading ---- */

typedef struct reader {
    const unsigned char *p, *end;
    rt_image_place place; /* from a crop comment, else all zero */
} reader;

static bool is_pnm_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* Digits at *p (at most 9), then the text `then`; false, with *p
 * anywhere, if not. */
static bool comment_field(const unsigned char **p, const unsigned char *end, const char *then, long *out)
{
    size_t n = strlen(then);
    int digits = 0;
    *out = 0;
    while (*p < end && **p >= '0' && **p <= '9' && digits < 9)
        *out = *out * 10 + (*(*p)++ - '0'), digits++;
    if (digits == 0 || (size_t)(end - *p) < n || memcmp(*p, then, n) != 0)
        return false;
    *p += n;
    return true;
}

/* A comment from its '#' to the end of its line; a crop comment, exactly
 * as place_put writes it, is kept in r->place. */
static void skip_comment(reader *r)
{
    static const char tag[] = PLACE_COMMENT " ";
    const unsigned char *p = r->p + sizeof tag - 1;
    long v[4];
    if ((size_t)(r->end - r->p) > sizeof tag - 1 && memcmp(r->p, tag, sizeof tag - 1) == 0 &&
        comment_field(&p, r->end, " ", &v[0]) && comment_field(&p, r->end, " of ", &v[1]) &&
        comment_field(&p, r->end, " ", &v[2]) && comment_field(&p, r->end, "\n", &v[3])) {
        r->place.x = (int)v[0], r->place.y = (int)v[1];
        r->place.full_width = (int)v[2], r->place.full_height = (int)v[3];
    }
    while (r->p < r->end && *r->p != '\n' && *r->p != '\r')
        r->p++;
}

/* Skips white space and, where comments are allowed, '#' comments. */
static void skip_space(reader *r, bool comments)
{
    while (r->p < r->end) {
        if (is_pnm_space(*r->p))
            r->p++;
        else if (comments && *r->p == '#')
            skip_comment(r);
        else
            break;
    }
}

/* A decimal integer of at most 9 digits (enough for every limit here). */
static bool read_uint(reader *r, bool comments, long *out)
{
    long v = 0;
    int digits = 0;
    skip_space(r, comments);
    while (r->p < r->end && *r->p >= '0' && *r->p <= '9') {
        if (++digits > 9)
            return false;
        v = v * 10 + (*r->p++ - '0');
    }
    *out = v;
    return digits > 0;
}

/* A PFM scale: an optional sign and a decimal number; only its sign matters. */
static bool read_scale(reader *r, int *sign)
{
    const unsigned char *start;
    bool nonzero = false;
    skip_space(r, true);
    *sign = 1;
    if (r->p < r->end && (*r->p == '-' || *r->p == '+'))
        *sign = *r->p++ == '-' ? -1 : 1;
    start = r->p;
    while (r->p < r->end && ((*r->p >= '0' && *r->p <= '9') || *r->p == '.' || *r->p == 'e' ||
                             *r->p == 'E' || *r->p == '-' || *r->p == '+')) {
        if (*r->p >= '1' && *r->p <= '9')
            nonzero = true;
        if (*r->p == 'e' || *r->p == 'E')
            break;
        r->p++;
    }
    /* skip an exponent, which cannot change the sign */
    while (r->p < r->end && !is_pnm_space(*r->p))
        r->p++;
    return r->p > start && nonzero;
}

/* Header end: exactly one white-space byte before the binary samples. */
static bool read_single_space(reader *r)
{
    if (r->p >= r->end || !is_pnm_space(*r->p))
        return false;
    r->p++;
    return true;
}

static rt_status decode_ppm(reader *r, bool ascii, rt_image *out, const rt_allocator *alloc)
{
    long w, h, maxval, i, n, v;
    size_t bytes;
    rt_status st;
    if (!read_uint(r, true, &w) || !read_uint(r, true, &h) || !read_uint(r, true, &maxval) ||
        maxval < 1 || maxval > 65535)
        return RT_ERR_FORMAT;
    if ((st = image_size_check(w, h)) != RT_OK)
        return st == RT_ERR_INVALID_ARGUMENT ? RT_ERR_FORMAT : st;
    n = w * h * 3;
    bytes = maxval > 255 ? 2 : 1;
    if (!ascii && (!read_single_space(r) || (size_t)(r->end - r->p) / bytes < (size_t)n))
        return RT_ERR_FORMAT;
    /* n ASCII values take a digit each and a separator between: refuse a
     * short file before allocating the pixels its header promises */
    if (ascii && (size_t)(r->end - r->p) < 2 * (size_t)n - 1)
        return RT_ERR_FORMAT;
    if ((st = rt_image_create(out, (int)w, (int)h, alloc)) != RT_OK)
        return st;
    for (i = 0; i < n; i++) {
        if (ascii) {
            if (!read_uint(r, true, &v))
                break;
        } else if (bytes == 2) {
            v = ((long)r->p[0] << 8) | r->p[1];
            r->p += 2;
        } else {
            v = *r->p++;
        }
        if (v > maxval)
            break;
        out->pixels[i] = (float)((double)v / (double)maxval);
    }
    if (i < n) {
        rt_image_free(out);
        return RT_ERR_FORMAT;
    }
    return RT_OK;
}

static rt_status decode_pfm(reader *r, int channels, rt_image *out, const rt_allocator *alloc)
{
    long w, h, x, y;
    int sign, c;
    rt_status st;
    if (!read_uint(r, true, &w) || !read_uint(r, true, &h) || !read_scale(r, &sign) ||
        !read_single_space(r))
        return RT_ERR_FORMAT;
    if ((st = image_size_check(w, h)) != RT_OK)
        return st == RT_ERR_INVALID_ARGUMENT ? RT_ERR_FORMAT : st;
    if ((size_t)(r->end - r->p) / 4 / (size_t)channels / (size_t)w < (size_t)h)
        return RT_ERR_FORMAT;
    if ((st = rt_image_create(out, (int)w, (int)h, alloc)) != RT_OK)
        return st;
    for (y = h - 1; y >= 0; y--)
        for (x = 0; x < w; x++) {
            float *px = rt_image_at(out, (int)x, (int)y);
            for (c = 0; c < channels; c++) {
                const unsigned char *b = r->p;
                uint32_t u = sign < 0 ? ((uint32_t)b[3] << 24 | (uint32_t)b[2] << 16 | (uint32_t)b[1] << 8 | b[0])
                                      : ((uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3]);
                memcpy(&px[c], &u, sizeof u);
                r->p += 4;
            }
            if (channels == 1)
                px[1] = px[2] = px[0];
        }
    return RT_OK;
}

/* The first two bytes of a PPM or PFM file. */
static bool image_magic(const unsigned char *p)
{
    return p[0] == 'P' && (p[1] == '6' || p[1] == '3' || p[1] == 'F' || p[1] == 'f');
}

/* The image decoded by r's header and samples. */
static rt_status decode(reader *r, rt_image *out, const rt_allocator *alloc)
{
    r->p += 2;
    switch (r->p[-1]) {
    case '6': return decode_ppm(r, false, out, alloc);
    case '3': return decode_ppm(r, true, out, alloc);
    case 'F': return decode_pfm(r, 3, out, alloc);
    default: return decode_pfm(r, 1, out, alloc);
    }
}

rt_status rt_image_decode(const void *data, size_t size, rt_image *out, const rt_allocator *alloc)
{
    reader r;
    rt_status st;
    memset(out, 0, sizeof *out);
    memset(&r, 0, sizeof r);
    r.p = data;
    r.end = r.p + size;
    if (size < 2 || !image_magic(r.p))
        return RT_ERR_FORMAT;
    if ((st = decode(&r, out, alloc)) != RT_OK)
        return st;
    if (!place_none(&r.place)) {
        if (!place_fits(&r.place, out->width, out->height)) {
            rt_image_free(out);
            return RT_ERR_FORMAT;
        }
        out->place = r.place;
    }
    return RT_OK;
}

/* Reads the whole of f into *buf (of *cap bytes, *len used), refusing it as
 * soon as it holds more than max_bytes or does not start like an image. */
static rt_status read_all(FILE *f, const rt_allocator *a, size_t max_bytes, unsigned char **buf,
                             size_t *len, size_t *cap)
{
    /* one byte past the limit tells a file of exactly max_bytes from a longer one */
    size_t want = max_bytes < (size_t)-1 ? max_bytes + 1 : max_bytes;
    for (;;) {
        size_t got;
        if (*len == *cap) {
            size_t ncap = *cap == 0 ? 65536 : *cap <= (size_t)-1 / 2 ? *cap * 2 : (size_t)-1;
            unsigned char *nb;
            if (ncap > want)
                ncap = want;
            nb = ncap > *cap ? a->fn(a->ud, *buf, *cap, ncap) : NULL;
            if (!nb)
                return RT_ERR_NO_MEMORY;
            *buf = nb;
            *cap = ncap;
        }
        got = fread(*buf + *len, 1, *cap - *len, f);
        /* only the first read can see the magic bytes arrive */
        if (*len < 2 && *len + got >= 2 && !image_magic(*buf))
            return RT_ERR_FORMAT;
        *len += got;
        if (*len > max_bytes)
            return RT_ERR_INPUT_TOO_LARGE;
        if (got == 0)
            return ferror(f) ? RT_ERR_IO : RT_OK;
    }
}

rt_status rt_image_read_limited(const char *path, rt_image *out, const rt_allocator *alloc,
                                size_t max_bytes)
{
    rt_allocator a = rti_allocator_resolve(alloc);
    FILE *f = rt_file_open(path, "rb");
    unsigned char *buf = NULL;
    size_t len = 0, cap = 0;
    rt_status st;
    memset(out, 0, sizeof *out);
    if (!f)
        return RT_ERR_IO;
    st = read_all(f, &a, max_bytes, &buf, &len, &cap);
    fclose(f);
    if (st == RT_OK)
        st = rt_image_decode(buf, len, out, &a);
    rti_mem_free(&a, buf, cap);
    return st;
}

rt_status rt_image_read(const char *path, rt_image *out, const rt_allocator *alloc)
{
    return rt_image_read_limited(path, out, alloc, RT_IMAGE_READ_MAX_BYTES);
}

/* ---- comparison ---- */

/* The bit pattern of v: "differing" means not bit-identical (so -0 and 0,
 * or two NaNs, count as different). */
static uint32_t float_bits(float v)
{
    uint32_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}

/* NaN or infinite: all exponent bits set, whatever the compiler does with
 * floating-point comparisons. */
static bool float_nonfinite(float v)
{
    return (float_bits(v) & 0x7f800000u) == 0x7f800000u;
}

rt_status rt_image_compare(const rt_image *a, const rt_image *b, rt_encoding enc, rt_image_diff *out)
{
    size_t i, n;
    double sum = 0, mse;
    encoder e;
    memset(out, 0, sizeof *out);
    if (a->width != b->width || a->height != b->height || !a->pixels || !b->pixels)
        return RT_ERR_INVALID_ARGUMENT;
    encoder_init(&e, enc);
    n = (size_t)a->width * (size_t)a->height;
    for (i = 0; i < n; i++) {
        bool differs = false, differs8 = false;
        int c;
        for (c = 0; c < 3; c++) {
            float va = a->pixels[3 * i + c], vb = b->pixels[3 * i + c];
            double d = fabs((double)va - (double)vb);
            if (!(d <= out->max_abs))
                out->max_abs = d;
            sum += d * d;
            differs = differs || float_bits(va) != float_bits(vb);
            differs8 = differs8 || encode(&e, va) != encode(&e, vb);
            out->nonfinite_a += float_nonfinite(va);
            out->nonfinite_b += float_nonfinite(vb);
        }
        out->differing += differs;
        out->differing_8bit += differs8;
    }
    if (out->nonfinite_a || out->nonfinite_b) {
        out->rmse = out->max_abs = HUGE_VAL;
        out->psnr = -HUGE_VAL;
        return RT_OK;
    }
    mse = sum / (double)(3 * n);
    out->rmse = sqrt(mse);
    out->psnr = mse > 0 ? 10 * log10(1 / mse) : HUGE_VAL;
    return RT_OK;
}
