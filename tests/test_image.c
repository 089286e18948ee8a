/* Tests of images and their files: a tiny asymmetric 3 x 2 picture (every
 * pixel and channel distinct, so flips and channel swaps show) written and
 * read back bit for bit as PPM and PFM, the exact bytes of both formats,
 * hand-built files in the other variants (big-endian PFM, ASCII P3, 16-bit
 * P6), malformed and truncated files, failed writes, the 8-bit encodings and
 * image comparison. Temporary files go to $BUILD (set by make test) or ".". */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "raytrace.h"
#include "check.h"
#define TEMP_FILE_PREFIX "test_image"
#include "temp_files.h"
#include "coded_image.h"

/* ---- helpers ---- */

/* Reads up to cap bytes of a file; returns the count, or -1. */
static long read_bytes(const char *path, unsigned char *buf, long cap)
{
    FILE *f = fopen(path, "rb");
    long n;
    if (!f)
        return -1;
    n = (long)fread(buf, 1, (size_t)cap, f);
    fclose(f);
    return n;
}

static bool write_bytes(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    bool ok;
    if (!f)
        return false;
    ok = fwrite(data, 1, n, f) == n;
    return fclose(f) == 0 && ok;
}

/* A float of the 3 x 2 PFM test picture: distinct, some beyond [0, 1]. */
static float float_at(int x, int y, int c)
{
    static const float v[18] = {0.1f, 0.2f, 0.3f, 1.5f, -0.25f, 3e-5f, 7.0f, 1e20f, 0.0f,
                                0.5f, 0.75f, 0.875f, 2.0f, 1e-30f, 65504.0f, 0.333f, 0.666f, 12.5f};
    return v[3 * (3 * y + x) + c];
}

/* IEEE single float as little- (le = true) or big-endian bytes. */
static void float_bytes(float v, bool le, unsigned char out[4])
{
    uint32_t u;
    int i;
    memcpy(&u, &v, 4);
    for (i = 0; i < 4; i++)
        out[le ? i : 3 - i] = (unsigned char)((u >> (8 * i)) & 0xff);
}

/* ---- create ---- */

static void test_image_create_gives_a_black_image_and_rejects_bad_sizes(void)
{
    rt_image img;
    int i;
    CHECK_STATUS(rt_image_create(&img, 4, 3, NULL), RT_OK);
    CHECK(img.pixels);
    CHECK(img.width == 4 && img.height == 3);
    if (img.pixels)
        for (i = 0; i < 36; i++)
            CHECK_PIXEL(&img, i / 3 % 4, i / 12, i % 3, 0, 0);
    /* row-major from the top, three floats per pixel */
    CHECK(rt_image_at(&img, 1, 2) == img.pixels + 3 * (2 * 4 + 1));
    rt_image_free(&img);
    CHECK(img.pixels == NULL);
    rt_image_free(&img); /* twice is fine */
    CHECK_STATUS(rt_image_create(&img, 0, 3, NULL), RT_ERR_INVALID_ARGUMENT);
    CHECK(img.pixels == NULL);
    CHECK_STATUS(rt_image_create(&img, 3, -1, NULL), RT_ERR_INVALID_ARGUMENT);
    CHECK(img.pixels == NULL);
    CHECK_STATUS(rt_image_create(&img, RT_IMAGE_MAX_SIDE + 1, 1, NULL), RT_ERR_TOO_LARGE);
    CHECK(img.pixels == NULL);
    CHECK_STATUS(rt_image_create(&img, RT_IMAGE_MAX_SIDE, RT_IMAGE_MAX_SIDE, NULL), RT_ERR_TOO_LARGE);
}

/* ---- PPM ---- */

static void test_ppm_bytes_are_p6_header_then_rgb_rows_from_the_top(void)
{
    const char *path = temp_path("bytes.ppm");
    static const char header[] = "P6\n3 2\n255\n";
    unsigned char buf[64];
    rt_image img;
    long n;
    int x, y, c;
    if (!make_coded_image(&img))
        return;
    CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_LINEAR), RT_OK);
    n = read_bytes(path, buf, sizeof buf);
    CHECK(n == (long)strlen(header) + 18);
    if (n == (long)strlen(header) + 18) {
        CHECK(memcmp(buf, header, strlen(header)) == 0);
        for (y = 0; y < 2; y++)
            for (x = 0; x < 3; x++)
                for (c = 0; c < 3; c++)
                    CHECK(buf[strlen(header) + 3 * (3 * y + x) + c] == code_at(x, y, c));
    }
    CHECK(!file_exists(temp_path("bytes.ppm.tmp")));
    remove(path);
    rt_image_free(&img);
}

static void test_ppm_written_and_read_back_is_bit_exact(void)
{
    const char *path = temp_path("roundtrip.ppm");
    rt_image img, back;
    if (!make_coded_image(&img))
        return;
    CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_LINEAR), RT_OK);
    CHECK_STATUS(rt_image_read(path, &back, NULL), RT_OK);
    CHECK(back.width == 3 && back.height == 2);
    if (back.pixels && back.width == 3 && back.height == 2)
        CHECK_IMAGE_SAME(&back, &img);
    remove(path);
    rt_image_free(&img);
    rt_image_free(&back);
}

/* Values at the sRGB decodings of the codes encode back to those codes. */
static void test_srgb_ppm_stores_the_codes_whose_decodings_were_written(void)
{
    const char *path = temp_path("srgb.ppm");
    rt_image img;
    unsigned char buf[64];
    int x, y, c;
    long n;
    CHECK_STATUS(rt_image_create(&img, 3, 2, NULL), RT_OK);
    if (!img.pixels)
        return;
    for (y = 0; y < 2; y++)
        for (x = 0; x < 3; x++)
            for (c = 0; c < 3; c++)
                rt_image_at(&img, x, y)[c] = rt_decode_8bit((unsigned char)code_at(x, y, c), RT_ENCODING_SRGB);
    CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_SRGB), RT_OK);
    n = read_bytes(path, buf, sizeof buf);
    CHECK(n == 11 + 18);
    if (n == 11 + 18)
        for (y = 0; y < 2; y++)
            for (x = 0; x < 3; x++)
                for (c = 0; c < 3; c++)
                    CHECK(buf[11 + 3 * (3 * y + x) + c] == code_at(x, y, c));
    remove(path);
    rt_image_free(&img);
}

static void test_ppm_clamps_to_0_1_and_writes_nan_as_0(void)
{
    const char *path = temp_path("clamp.ppm");
    volatile float zero = 0;
    unsigned char buf[32];
    rt_image img;
    CHECK_STATUS(rt_image_create(&img, 1, 1, NULL), RT_OK);
    if (!img.pixels)
        return;
    img.pixels[0] = -3;
    img.pixels[1] = 7;
    img.pixels[2] = zero / zero;
    CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_SRGB), RT_OK);
    CHECK(read_bytes(path, buf, sizeof buf) == 11 + 3); /* "P6\n1 1\n255\n" is 11 bytes */
    CHECK(buf[11] == 0 && buf[12] == 255 && buf[13] == 0);
    remove(path);
    rt_image_free(&img);
}

/* ---- PFM ---- */

static bool make_float_image(rt_image *img)
{
    return make_test_image(img, float_at);
}

static void test_pfm_bytes_are_pf_header_then_little_endian_rows_from_the_bottom(void)
{
    const char *path = temp_path("bytes.pfm");
    static const char header[] = "PF\n3 2\n-1.0\n";
    size_t h = strlen(header);
    unsigned char buf[128], want[4];
    rt_image img;
    long n;
    int x, y, c;
    if (!make_float_image(&img))
        return;
    CHECK_STATUS(rt_image_write_pfm(&img, path), RT_OK);
    n = read_bytes(path, buf, sizeof buf);
    CHECK(n == (long)(h + 72));
    if (n == (long)(h + 72)) {
        CHECK(memcmp(buf, header, h) == 0);
        for (y = 0; y < 2; y++) /* file row 0 is image row 1 */
            for (x = 0; x < 3; x++)
                for (c = 0; c < 3; c++) {
                    float_bytes(float_at(x, 1 - y, c), true, want);
                    CHECK(memcmp(buf + h + 4 * (3 * (3 * y + x) + c), want, 4) == 0);
                }
    }
    remove(path);
    rt_image_free(&img);
}

static void test_pfm_written_and_read_back_is_bit_exact(void)
{
    const char *path = temp_path("roundtrip.pfm");
    rt_image img, back;
    if (!make_float_image(&img))
        return;
    CHECK_STATUS(rt_image_write_pfm(&img, path), RT_OK);
    CHECK_STATUS(rt_image_read(path, &back, NULL), RT_OK);
    CHECK(back.width == 3 && back.height == 2);
    if (back.pixels && back.width == 3 && back.height == 2)
        CHECK_IMAGE_SAME(&back, &img);
    remove(path);
    rt_image_free(&img);
    rt_image_free(&back);
}

static rt_status decode_text(const char *text, rt_image *img)
{
    return rt_image_decode(text, strlen(text), img, NULL);
}

/* A tile (a place with a full size) has the crop comment as the header's
 * second line, in PPM and PFM; read back, the place and the pixels are
 * the same. */
static void test_a_tile_records_its_place_in_a_header_comment_and_reads_it_back(void)
{
    static const char *const headers[2] = {"P6\n# raytrace crop 7 5 of 10 12\n3 2\n255\n",
                                           "PF\n# raytrace crop 7 5 of 10 12\n3 2\n-1.0\n"};
    int k;
    for (k = 0; k < 2; k++) {
        const char *path = temp_path(k == 0 ? "tile.ppm" : "tile.pfm");
        unsigned char buf[256];
        rt_image img, back;
        long n;
        if (!(k == 0 ? make_coded_image(&img) : make_float_image(&img)))
            return;
        img.place.x = 7, img.place.y = 5, img.place.full_width = 10, img.place.full_height = 12;
        CHECK_STATUS(k == 0 ? rt_image_write_ppm(&img, path, RT_ENCODING_LINEAR) : rt_image_write_pfm(&img, path),
                     RT_OK);
        n = read_bytes(path, buf, sizeof buf);
        CHECK(n == (long)strlen(headers[k]) + (k == 0 ? 18 : 72));
        CHECK(n > 0 && memcmp(buf, headers[k], strlen(headers[k])) == 0);
        CHECK_STATUS(rt_image_read(path, &back, NULL), RT_OK);
        CHECK(back.place.x == 7 && back.place.y == 5 && back.place.full_width == 10 && back.place.full_height == 12);
        if (back.pixels && back.width == 3 && back.height == 2)
            CHECK_IMAGE_SAME(&back, &img);
        remove(path);
        rt_image_free(&img);
        rt_image_free(&back);
    }
}

/* A place the image does not fit is refused by the writers, nothing
 * written. */
static void test_a_place_the_tile_does_not_fit_is_not_written(void)
{
    static const int bad[][4] = {{-1, 0, 10, 12}, {0, -1, 10, 12}, {8, 0, 10, 12}, {0, 11, 10, 12},
                                 {0, 0, 0, 12}, {0, 0, 70000, 12}};
    const char *path = temp_path("badplace.ppm");
    unsigned char buf[8];
    rt_image img;
    size_t i;
    if (!make_coded_image(&img))
        return;
    remove(path);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        img.place.x = bad[i][0], img.place.y = bad[i][1];
        img.place.full_width = bad[i][2], img.place.full_height = bad[i][3];
        CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_LINEAR), RT_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(rt_image_write_pfm(&img, path), RT_ERR_INVALID_ARGUMENT);
        CHECK(read_bytes(path, buf, sizeof buf) < 0);
    }
    rt_image_free(&img);
}

/* Other comments are skipped in PFM as in PPM and give no place; a crop
 * comment whose tile does not fit its full image, or beyond the size
 * limit, is a format error. */
static void test_crop_comments_that_do_not_fit_are_refused_and_others_are_skipped(void)
{
    static const char *const bad[] = {
        "P6\n# raytrace crop 2 0 of 3 1\n2 1\n255\nabcdef",     /* 2 + 2 > 3 */
        "P6\n# raytrace crop 0 1 of 2 1\n2 1\n255\nabcdef",     /* 1 + 1 > 1 */
        "P6\n# raytrace crop 0 0 of 0 1\n2 1\n255\nabcdef",     /* no full width */
        "P6\n# raytrace crop 0 0 of 70000 1\n2 1\n255\nabcdef", /* beyond the side limit */
    };
    unsigned char pfm[64];
    const char *head = "PF\n# a comment\n1 1\n# another\n-1.0\n";
    size_t i, h = strlen(head);
    rt_image img;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        CHECK_STATUS(decode_text(bad[i], &img), RT_ERR_FORMAT);
        CHECK(img.pixels == NULL);
    }
    CHECK_STATUS(decode_text("P6\n# raytrace crop 1 0 of 3 1 (more)\n2 1\n255\nabcdef", &img), RT_OK);
    CHECK(img.place.full_width == 0);
    rt_image_free(&img);
    memcpy(pfm, head, h);
    float_bytes(0.5f, true, pfm + h), float_bytes(0.25f, true, pfm + h + 4), float_bytes(2, true, pfm + h + 8);
    CHECK_STATUS(rt_image_decode(pfm, h + 12, &img, NULL), RT_OK);
    CHECK(img.pixels && img.pixels[0] == 0.5f && img.pixels[1] == 0.25f && img.pixels[2] == 2);
    CHECK(img.place.full_width == 0);
    rt_image_free(&img);
}

/* A positive scale means big-endian samples. */
static void test_big_endian_pfm_reads_correctly(void)
{
    static const char header[] = "PF\n3 2\n1.0\n";
    unsigned char file[128];
    size_t h = strlen(header);
    rt_image img;
    int x, y, c;
    memcpy(file, header, h);
    for (y = 0; y < 2; y++)
        for (x = 0; x < 3; x++)
            for (c = 0; c < 3; c++)
                float_bytes(float_at(x, 1 - y, c), false, file + h + 4 * (3 * (3 * y + x) + c));
    CHECK_STATUS(rt_image_decode(file, h + 72, &img, NULL), RT_OK);
    CHECK(img.width == 3 && img.height == 2);
    if (img.pixels && img.width == 3 && img.height == 2)
        for (y = 0; y < 2; y++)
            for (x = 0; x < 3; x++)
                for (c = 0; c < 3; c++)
                    CHECK_PIXEL(&img, x, y, c, float_at(x, y, c), 0);
    rt_image_free(&img);
}

static void test_greyscale_pfm_fills_all_three_channels(void)
{
    static const char header[] = "Pf\n2 1\n-1.0\n";
    unsigned char file[64];
    size_t h = strlen(header);
    rt_image img;
    int c;
    memcpy(file, header, h);
    float_bytes(0.25f, true, file + h);
    float_bytes(4.0f, true, file + h + 4);
    CHECK_STATUS(rt_image_decode(file, h + 8, &img, NULL), RT_OK);
    if (img.pixels) {
        for (c = 0; c < 3; c++) {
            CHECK_PIXEL(&img, 0, 0, c, 0.25f, 0);
            CHECK_PIXEL(&img, 1, 0, c, 4.0f, 0);
        }
    }
    rt_image_free(&img);
}

/* ---- other PPM variants ---- */

static void test_ascii_p3_with_comments_reads_code_over_maxval(void)
{
    static const char file[] = "P3\n# a comment\n2 1 # another\n7\n0 1 2\n3 4\t7\n";
    rt_image img;
    int i;
    CHECK_STATUS(rt_image_decode(file, strlen(file), &img, NULL), RT_OK);
    CHECK(img.width == 2 && img.height == 1);
    if (img.pixels)
        for (i = 0; i < 6; i++)
            CHECK_REL(img.pixels[i], (i == 5 ? 7 : i) / 7.0, FLT_EPSILON);
    rt_image_free(&img);
}

/* maxval 65535: two bytes per sample, most significant first. */
static void test_16_bit_p6_reads_big_endian_samples(void)
{
    static const unsigned char file[] = {'P', '6', '\n', '2', ' ', '1', '\n', '6', '5', '5', '3', '5', '\n',
                                         0x01, 0x02, 0xff, 0xff, 0x00, 0x00, 0x80, 0x00, 0x00, 0xff, 0x12, 0x34};
    static const long want[6] = {0x0102, 0xffff, 0, 0x8000, 0x00ff, 0x1234};
    rt_image img;
    int i;
    CHECK_STATUS(rt_image_decode(file, sizeof file, &img, NULL), RT_OK);
    CHECK(img.width == 2 && img.height == 1);
    if (img.pixels)
        for (i = 0; i < 6; i++)
            CHECK_REL(img.pixels[i], want[i] / 65535.0, FLT_EPSILON);
    rt_image_free(&img);
}

/* ---- malformed files ---- */

static void test_malformed_files_are_rejected_without_pixels(void)
{
    static const char *format_errors[] = {
        "", "P", "P5\n1 1\n255\n\0\0\0", "Q6\n1 1\n255\nabc", "p6\n1 1\n255\nabc", "P7\n1 1\n255\nabc",
        "P6\n1 1\n0\nabc",           /* maxval 0 */
        "P6\n1 1\n65536\nabcdef",    /* maxval too big */
        "P6\n0 1\n255\n",            /* no pixels */
        "P6\n1\n255\nabc",           /* missing height */
        "P6\n-1 1\n255\nabc",        /* negative width */
        "P6\n2 1\n255\nabc",         /* one pixel of data short */
        "P6\n1 1\n255",              /* header not ended */
        "P3\n1 1\n7\n0 8 0\n",       /* a value above maxval */
        "P3\n2 1\n255\n1 2 3 4 5\n", /* one value short */
        "P3\n1 1\n255\n1 x 3\n",     /* not a number */
        "PF\n1 1\n-1.0\nabcdefgh",   /* 8 of 12 bytes */
        "PF\n1 1\n0.0\nabcdefghijkl",/* zero scale */
        "PF\n1 1\nabcdefghijkl",     /* no scale */
        "Pf\n2 1\n-1.0\nabcd",       /* 4 of 8 bytes */
    };
    rt_image img;
    size_t i;
    for (i = 0; i < sizeof format_errors / sizeof *format_errors; i++) {
        rt_status st = decode_text(format_errors[i], &img);
        CHECK_STATUS(st, RT_ERR_FORMAT);
        if (st != RT_ERR_FORMAT)
            printf("    case %d gave %s\n", (int)i, rt_status_string(st));
        CHECK(img.pixels == NULL);
        rt_image_free(&img);
    }
}

static void test_16_bit_sample_above_maxval_is_rejected(void)
{
    /* maxval 1000 (> 255, so two bytes), sample 1001 = 0x03e9 */
    static const unsigned char file[] = {'P', '6', ' ', '1', ' ', '1', ' ', '1', '0', '0', '0', '\n',
                                         0x00, 0x01, 0x03, 0xe9, 0x00, 0x00};
    rt_image img;
    CHECK_STATUS(rt_image_decode(file, sizeof file, &img, NULL), RT_ERR_FORMAT);
    CHECK(img.pixels == NULL);
}

static void test_huge_sizes_are_too_large_and_allocate_nothing(void)
{
    rt_image img;
    rt_status st;
    CHECK_STATUS(decode_text("P6\n100000 1\n255\nabc", &img), RT_ERR_TOO_LARGE);
    CHECK(img.pixels == NULL);
    CHECK_STATUS(decode_text("P6\n60000 60000\n255\nabc", &img), RT_ERR_TOO_LARGE);
    CHECK(img.pixels == NULL);
    CHECK_STATUS(decode_text("PF\n1 100000\n-1\nabcdefghijkl", &img), RT_ERR_TOO_LARGE);
    CHECK(img.pixels == NULL);
    st = decode_text("P6\n99999999999999999999 1\n255\nabc", &img);
    CHECK((st == RT_ERR_FORMAT || st == RT_ERR_TOO_LARGE) && img.pixels == NULL);
    st = decode_text("P3\n4294967297 4294967297\n255\n0 0 0\n", &img);
    CHECK((st == RT_ERR_FORMAT || st == RT_ERR_TOO_LARGE) && img.pixels == NULL);
}

/* An allocator that refuses blocks over 1 MiB, as on a small machine. */
static void *small_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    size_t *largest = ud;
    (void)old_size;
    if (new_size == 0) {
        free(ptr);
        return NULL;
    }
    if (new_size > *largest)
        *largest = new_size;
    return new_size > ((size_t)1 << 20) ? NULL : realloc(ptr, new_size);
}

/* A P3 header promising 2^27 pixels followed by three values is malformed
 * (each value needs a digit and a separator), whatever the memory: the
 * reader says so before asking for 1.5 GiB of pixels. */
static void test_truncated_ascii_ppm_is_a_format_error_even_when_memory_is_short(void)
{
    size_t largest = 0;
    rt_allocator a;
    rt_image img;
    static const char big[] = "P3\n65536 2048\n255\n0 0 0\n", small[] = "P3 1 1 255 0 51 255";
    a.fn = small_alloc;
    a.ud = &largest;
    CHECK_STATUS(rt_image_decode(big, strlen(big), &img, &a), RT_ERR_FORMAT);
    CHECK(img.pixels == NULL);
    CHECK(largest <= ((size_t)1 << 20));
    /* while a complete small one still reads through the same allocator */
    CHECK_STATUS(rt_image_decode(small, strlen(small), &img, &a), RT_OK);
    CHECK(img.pixels);
    if (img.pixels) {
        CHECK_PIXEL(&img, 0, 0, 0, 0, 0);
        CHECK_PIXEL(&img, 0, 0, 2, 1, 0);
    }
    rt_image_free(&img);
}

/* Every proper prefix of a valid binary file is rejected. */
static void test_every_truncation_of_a_valid_file_is_rejected(void)
{
    const char *paths[2];
    unsigned char buf[256];
    rt_image img, back;
    int k;
    long n, len;
    paths[0] = temp_path("trunc.ppm");
    paths[1] = temp_path("trunc.pfm");
    if (!make_float_image(&img))
        return;
    CHECK_STATUS(rt_image_write_ppm(&img, paths[0], RT_ENCODING_SRGB), RT_OK);
    CHECK_STATUS(rt_image_write_pfm(&img, paths[1]), RT_OK);
    for (k = 0; k < 2; k++) {
        len = read_bytes(paths[k], buf, sizeof buf);
        CHECK(len > 0);
        for (n = 0; n < len; n++) {
            rt_status st = rt_image_decode(buf, (size_t)n, &back, NULL);
            CHECK_STATUS(st, RT_ERR_FORMAT);
            if (st != RT_ERR_FORMAT)
                printf("    file %d cut to %ld bytes gave %s\n", k, n, rt_status_string(st));
            rt_image_free(&back);
        }
        CHECK_STATUS(rt_image_decode(buf, (size_t)len, &back, NULL), RT_OK);
        rt_image_free(&back);
        remove(paths[k]);
    }
    rt_image_free(&img);
}

/* Random byte changes to valid files must never crash the reader (run with
 * SAN=1 to catch reads out of bounds); seed printed on failure. */
static void test_randomly_corrupted_files_decode_or_fail_cleanly(void)
{
    const unsigned seed = 0x1ade5u;
    const char *paths[2];
    unsigned char orig[256], buf[256];
    uint32_t s = seed;
    rt_image img, back;
    int k, i, j, bad = 0;
    paths[0] = temp_path("fuzz.ppm");
    paths[1] = temp_path("fuzz.pfm");
    if (!make_float_image(&img))
        return;
    CHECK_STATUS(rt_image_write_ppm(&img, paths[0], RT_ENCODING_SRGB), RT_OK);
    CHECK_STATUS(rt_image_write_pfm(&img, paths[1]), RT_OK);
    for (k = 0; k < 2; k++) {
        long len = read_bytes(paths[k], orig, sizeof orig);
        for (i = 0; i < 2000 && len > 0; i++) {
            rt_status st;
            memcpy(buf, orig, (size_t)len);
            for (j = 0; j < 3; j++) {
                s = s * 1664525u + 1013904223u;
                buf[(s >> 8) % (uint32_t)len] = (unsigned char)(s >> 24);
            }
            st = rt_image_decode(buf, (size_t)len, &back, NULL);
            if (st == RT_OK && (back.width < 1 || back.height < 1 || !back.pixels))
                bad++;
            if (st != RT_OK && st != RT_ERR_FORMAT && st != RT_ERR_TOO_LARGE)
                bad++;
            if (st != RT_OK && back.pixels)
                bad++;
            rt_image_free(&back);
        }
        remove(paths[k]);
    }
    CHECK(bad == 0);
    if (bad)
        printf("    seed %#x: %d bad results\n", seed, bad);
    rt_image_free(&img);
}

/* ---- failures on write and read ---- */

static void test_write_into_a_missing_directory_is_an_io_error_and_leaves_no_file(void)
{
    const char *ppm = temp_path("no-such-dir/out.ppm"), *pfm = temp_path("no-such-dir/out.pfm");
    char tmp[600];
    rt_image img;
    if (!make_coded_image(&img))
        return;
    CHECK_STATUS(rt_image_write_ppm(&img, ppm, RT_ENCODING_SRGB), RT_ERR_IO);
    CHECK_STATUS(rt_image_write_pfm(&img, pfm), RT_ERR_IO);
    CHECK(!file_exists(ppm) && !file_exists(pfm));
    sprintf(tmp, "%.500s.tmp", ppm);
    CHECK(!file_exists(tmp));
    rt_image_free(&img);
}

/* Counts live blocks. */
static void *live_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    long *live = ud;
    (void)old_size;
    if (new_size == 0) {
        *live -= ptr != NULL;
        free(ptr);
        return NULL;
    }
    if (ptr)
        return realloc(ptr, new_size);
    ptr = malloc(new_size);
    *live += ptr != NULL;
    return ptr;
}

static void test_failed_write_keeps_the_previous_file(void)
{
    const char *path = temp_path("keep.ppm");
    unsigned char buf[64];
    rt_image img, empty;
    long live = 0;
    if (!make_coded_image(&img))
        return;
    CHECK_STATUS(rt_image_write_ppm(&img, path, RT_ENCODING_LINEAR), RT_OK);
    /* no pixels: refused before touching the file, and nothing kept */
    memset(&empty, 0, sizeof empty);
    empty.alloc.fn = live_alloc;
    empty.alloc.ud = &live;
    CHECK_STATUS(rt_image_write_ppm(&empty, path, RT_ENCODING_LINEAR), RT_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(rt_image_write_pfm(&empty, path), RT_ERR_INVALID_ARGUMENT);
    CHECK(live == 0);
    CHECK(read_bytes(path, buf, sizeof buf) == 11 + 18 && buf[11] == code_at(0, 0, 0));
    remove(path);
    rt_image_free(&img);
}

static void test_stream_writer_reports_a_failed_write_as_io_error(void)
{
    const char *path = temp_path("readonly.bin");
    rt_image img;
    FILE *f;
    if (!make_coded_image(&img))
        return;
    CHECK(write_bytes(path, "x", 1));
    f = fopen(path, "rb"); /* a stream that cannot be written */
    CHECK(f != NULL);
    if (f) {
        CHECK_STATUS(rt_image_write_ppm_stream(&img, f, RT_ENCODING_SRGB), RT_ERR_IO);
        CHECK_STATUS(rt_image_write_pfm_stream(&img, f), RT_ERR_IO);
        fclose(f);
    }
    remove(path);
    rt_image_free(&img);
}

static void test_reading_a_missing_file_is_an_io_error(void)
{
    rt_image img;
    CHECK_STATUS(rt_image_read(temp_path("does-not-exist.ppm"), &img, NULL), RT_ERR_IO);
    CHECK(img.pixels == NULL);
}

/* ---- encodings ---- */

static void test_8_bit_encodings_round_trip_every_code(void)
{
    int c;
    for (c = 0; c < 256; c++) {
        CHECK(rt_encode_8bit(rt_decode_8bit((unsigned char)c, RT_ENCODING_SRGB), RT_ENCODING_SRGB) == c);
        CHECK(rt_encode_8bit(rt_decode_8bit((unsigned char)c, RT_ENCODING_LINEAR), RT_ENCODING_LINEAR) == c);
    }
}

static void test_srgb_decoding_follows_the_srgb_curve(void)
{
    int c;
    float prev = -1;
    for (c = 0; c < 256; c++) {
        long double x = c / 255.0L;
        long double want = x <= 0.04045L ? x / 12.92L : powl((x + 0.055L) / 1.055L, 2.4L);
        float v = rt_decode_8bit((unsigned char)c, RT_ENCODING_SRGB);
        CHECK_REL(v, want, FLT_EPSILON);
        CHECK(v > prev);
        prev = v;
    }
    CHECK(rt_decode_8bit(0, RT_ENCODING_SRGB) == 0 && rt_decode_8bit(255, RT_ENCODING_SRGB) == 1);
    CHECK_REL(rt_decode_8bit(51, RT_ENCODING_LINEAR), 0.2, FLT_EPSILON);
}

static void test_8_bit_encoding_clamps_and_maps_nan_to_0(void)
{
    volatile float zero = 0;
    CHECK(rt_encode_8bit(-1, RT_ENCODING_SRGB) == 0 && rt_encode_8bit(2, RT_ENCODING_SRGB) == 255);
    CHECK(rt_encode_8bit(-1, RT_ENCODING_LINEAR) == 0 && rt_encode_8bit(1e30f, RT_ENCODING_LINEAR) == 255);
    CHECK(rt_encode_8bit(zero / zero, RT_ENCODING_SRGB) == 0);
    /* linear rounds to nearest: 0.5 -> 127.5 + 0.5 -> 128 */
    CHECK(rt_encode_8bit(0.5f, RT_ENCODING_LINEAR) == 128);
    /* sRGB lifts the darks: linear 0.5 is about 0.735 -> 188 */
    CHECK(rt_encode_8bit(0.5f, RT_ENCODING_SRGB) == 188);
}

/* ---- comparison ---- */

static void test_image_compared_with_itself_has_zero_difference(void)
{
    rt_image img;
    rt_image_diff d;
    if (!make_float_image(&img))
        return;
    CHECK_STATUS(rt_image_compare(&img, &img, RT_ENCODING_SRGB, &d), RT_OK);
    CHECK(d.rmse == 0 && d.max_abs == 0 && d.differing == 0 && d.differing_8bit == 0);
    CHECK(d.psnr == HUGE_VAL);
    rt_image_free(&img);
}

/* 2 x 1 images all 0.25 but one channel 0.75 in b: one difference of 0.5
 * among 6 values, rmse = 0.5 / sqrt 6, psnr = 10 log10(24). */
static void test_image_compare_of_a_known_difference(void)
{
    rt_image a, b, big;
    rt_image_diff d;
    int i;
    CHECK_STATUS(rt_image_create(&a, 2, 1, NULL), RT_OK);
    CHECK_STATUS(rt_image_create(&b, 2, 1, NULL), RT_OK);
    if (!a.pixels || !b.pixels)
        return;
    for (i = 0; i < 6; i++)
        a.pixels[i] = b.pixels[i] = 0.25f;
    b.pixels[4] = 0.75f;
    CHECK_STATUS(rt_image_compare(&a, &b, RT_ENCODING_LINEAR, &d), RT_OK);
    CHECK_REL(d.rmse, 0.5 / sqrt(6.0), 4 * DBL_EPSILON);
    CHECK_REL(d.psnr, 10 * log10(24.0), 4 * DBL_EPSILON);
    CHECK(d.max_abs == 0.5 && d.differing == 1 && d.differing_8bit == 1);
    /* a difference of one float ulp changes a pixel but not its 8-bit code */
    b.pixels[4] = 0.25f;
    b.pixels[0] = nextafterf(0.25f, 1.0f);
    CHECK_STATUS(rt_image_compare(&a, &b, RT_ENCODING_SRGB, &d), RT_OK);
    CHECK(d.differing == 1 && d.differing_8bit == 0);
    CHECK(d.max_abs == (double)nextafterf(0.25f, 1.0f) - 0.25);
    /* sizes must match */
    CHECK_STATUS(rt_image_create(&big, 1, 2, NULL), RT_OK);
    CHECK_STATUS(rt_image_compare(&a, &big, RT_ENCODING_SRGB, &d), RT_ERR_INVALID_ARGUMENT);
    rt_image_free(&a);
    rt_image_free(&b);
    rt_image_free(&big);
}

/* ---- the byte limit of the readers ---- */

/* Counts the bytes the reader holds at its peak (realloc and free). */
typedef struct peak_counter {
    size_t now, peak;
} peak_counter;

static void *peak_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    peak_counter *c = ud;
    c->now -= ptr ? old_size : 0;
    if (new_size == 0) {
        free(ptr);
        return NULL;
    }
    ptr = realloc(ptr, new_size);
    c->now += ptr ? new_size : old_size;
    if (c->now > c->peak)
        c->peak = c->now;
    return ptr;
}

/* "P3\n1 1\n255\n1 2 3" then `pad` spaces: a valid file of 16 + pad bytes. */
static bool write_padded_p3(const char *path, size_t pad)
{
    static const char head[] = "P3\n1 1\n255\n1 2 3";
    char *buf = malloc(sizeof head - 1 + pad);
    bool ok;
    if (!buf)
        return false;
    memcpy(buf, head, sizeof head - 1);
    memset(buf + sizeof head - 1, ' ', pad);
    ok = write_bytes(path, buf, sizeof head - 1 + pad);
    free(buf);
    return ok;
}

/* A file of exactly max_bytes reads; one byte more is RT_ERR_INPUT_TOO_LARGE,
 * and the reader then held at most max_bytes + 1 bytes beside no pixels. */
static void test_read_limit_accepts_max_bytes_and_refuses_one_more(void)
{
    const char *path = temp_path("limit.ppm");
    const size_t size = 16 + 300000;
    peak_counter c = {0, 0};
    rt_allocator a;
    rt_image img;
    a.fn = peak_alloc;
    a.ud = &c;
    CHECK(write_padded_p3(path, size - 16));
    CHECK_STATUS(rt_image_read_limited(path, &img, &a, size), RT_OK);
    CHECK(img.width == 1 && img.height == 1);
    if (img.pixels)
        CHECK_PIXEL(&img, 0, 0, 2, (float)(3 / 255.0), 0);
    rt_image_free(&img);
    c.peak = 0;
    CHECK_STATUS(rt_image_read_limited(path, &img, &a, size - 1), RT_ERR_INPUT_TOO_LARGE);
    CHECK(img.pixels == NULL);
    CHECK(c.peak <= size && c.now == 0);
    c.peak = 0;
    CHECK_STATUS(rt_image_read_limited(path, &img, &a, 100), RT_ERR_INPUT_TOO_LARGE);
    CHECK(img.pixels == NULL);
    CHECK(c.peak == 101 && c.now == 0);
    CHECK_STATUS(rt_image_read_limited(path, &img, &a, 0), RT_ERR_INPUT_TOO_LARGE);
    CHECK(c.now == 0);
    /* the default limit is that of the largest binary image, with room for a header */
    CHECK_STATUS(rt_image_read(path, &img, NULL), RT_OK);
    rt_image_free(&img);
    CHECK(RT_IMAGE_READ_MAX_BYTES >= (size_t)RT_IMAGE_MAX_PIXELS * 3 * 4 + 4096);
    CHECK(remove(path) == 0);
}

/* A file that does not start with P6, P3, PF or Pf is refused after its
 * first bytes: /dev/zero, which never ends, costs one 64 KiB read. */
static void test_a_file_not_starting_like_an_image_is_refused_at_once(void)
{
    const char *path = temp_path("not-an-image.txt");
    peak_counter c = {0, 0};
    rt_allocator a;
    rt_image img;
    a.fn = peak_alloc;
    a.ud = &c;
    CHECK(write_bytes(path, "P5\n1 1\n255\nx", 12));
    CHECK_STATUS(rt_image_read_limited(path, &img, &a, 1000), RT_ERR_FORMAT);
    CHECK(img.pixels == NULL);
    CHECK(remove(path) == 0);
#if defined(__unix__) || defined(__APPLE__)
    c.peak = 0;
    CHECK_STATUS(rt_image_read_limited("/dev/zero", &img, &a, (size_t)-1), RT_ERR_FORMAT);
    CHECK(img.pixels == NULL);
    CHECK(c.peak <= 65536 && c.now == 0);
    CHECK_STATUS(rt_image_read("/dev/zero", &img, NULL), RT_ERR_FORMAT);
#endif
}

/* ---- NaN and infinity in comparisons ---- */

/* One NaN in a and one +inf in b: each counted, and rmse, max_abs and psnr
 * say the images are infinitely far apart, even where both hold the same
 * NaN bits (a NaN is not a match for anything). */
static void test_nan_and_inf_samples_are_counted_and_never_compare_equal(void)
{
    rt_image a, b;
    rt_image_diff d;
    float nan = (float)NAN, inf = (float)HUGE_VAL;
    CHECK(make_coded_image(&a) && make_coded_image(&b));
    if (!a.pixels || !b.pixels)
        return;
    a.pixels[4] = nan;
    CHECK_STATUS(rt_image_compare(&a, &b, RT_ENCODING_LINEAR, &d), RT_OK);
    CHECK(d.nonfinite_a == 1 && d.nonfinite_b == 0);
    CHECK(d.rmse == HUGE_VAL && d.max_abs == HUGE_VAL && d.psnr == -HUGE_VAL);
    CHECK(d.differing == 1);
    b.pixels[4] = nan;
    b.pixels[17] = inf;
    b.pixels[16] = -inf;
    CHECK_STATUS(rt_image_compare(&a, &b, RT_ENCODING_LINEAR, &d), RT_OK);
    CHECK(d.nonfinite_a == 1 && d.nonfinite_b == 3);
    CHECK(d.rmse == HUGE_VAL && d.psnr == -HUGE_VAL);
    /* an image of NaNs compared with itself: bit-identical, still no match */
    CHECK_STATUS(rt_image_compare(&a, &a, RT_ENCODING_LINEAR, &d), RT_OK);
    CHECK(d.differing == 0 && d.nonfinite_a == 1 && d.nonfinite_b == 1 && d.psnr == -HUGE_VAL);
    /* finite images count none */
    a.pixels[4] = 0.5f;
    CHECK_STATUS(rt_image_compare(&a, &a, RT_ENCODING_LINEAR, &d), RT_OK);
    CHECK(d.nonfinite_a == 0 && d.nonfinite_b == 0 && d.rmse == 0 && d.psnr == HUGE_VAL);
    rt_image_free(&a);
    rt_image_free(&b);
}

/* ---- the writers' 8-bit table against rt_encode_8bit ---- */

static float float_from_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* The values of the sweep: every 2048th float of (0, 1], and the 65 floats
 * on either side of each point where rt_encode_8bit's code changes (found
 * here by bisection, independently of the writer), then a few special
 * values. Returns how many it wrote (at most cap). */
static size_t encoding_sweep(rt_encoding enc, float *v, size_t cap)
{
    const uint32_t one = 0x3f800000u;
    size_t n = 0;
    uint32_t u;
    int k, d;
    for (u = 1; u <= one && n < cap; u += 2048)
        v[n++] = float_from_bits(u);
    for (k = 1; k < 256; k++) {
        uint32_t lo = 0, hi = one;
        while (hi - lo > 1) {
            uint32_t mid = lo + (hi - lo) / 2;
            if (rt_encode_8bit(float_from_bits(mid), enc) >= k)
                hi = mid;
            else
                lo = mid;
        }
        for (d = -65; d <= 65 && n < cap; d++)
            if ((int64_t)hi + d > 0)
                v[n++] = float_from_bits((uint32_t)((int64_t)hi + d));
    }
    if (n + 10 <= cap) {
        v[n++] = 0;
        v[n++] = -0.0f;
        v[n++] = -1;
        v[n++] = 1;
        v[n++] = 2;
        v[n++] = float_from_bits(0x7fc00000u); /* NaN */
        v[n++] = float_from_bits(0xffc00000u); /* NaN with the sign bit */
        v[n++] = float_from_bits(0x7f800000u); /* +infinity */
        v[n++] = float_from_bits(0x7f7fffffu); /* the largest float */
        v[n++] = float_from_bits(0xff800000u); /* -infinity */
    }
    return n;
}

/* The PPM writer's bytes are rt_encode_8bit's, value for value, in both
 * encodings, and rt_image_compare counts 8-bit differences the same way. */
static void test_ppm_bytes_equal_rt_encode_8bit_over_a_dense_sweep(void)
{
    enum { W = 512, H = 400 };
    rt_encoding encs[2] = {RT_ENCODING_SRGB, RT_ENCODING_LINEAR};
    float *v = malloc(sizeof(float) * W * H * 3);
    unsigned char *bytes = malloc((size_t)W * H * 3);
    int e;
    CHECK(v != NULL && bytes != NULL);
    for (e = 0; e < 2 && v && bytes; e++) {
        rt_image a, b;
        rt_image_diff diff;
        size_t n = encoding_sweep(encs[e], v, (size_t)W * H * 3), i, bad = 0, differ8 = 0, pixels_differ8 = 0;
        char header[32];
        FILE *f = tmpfile();
        CHECK(n > 500000);
        CHECK_STATUS(rt_image_create(&a, W, H, NULL), RT_OK);
        CHECK_STATUS(rt_image_create(&b, W, H, NULL), RT_OK);
        if (!f || !a.pixels || !b.pixels) {
            if (f)
                fclose(f);
            rt_image_free(&a);
            rt_image_free(&b);
            break;
        }
        for (i = 0; i < (size_t)W * H * 3; i++) {
            float x = i < n ? v[i] : 0.5f;
            a.pixels[i] = x;
            /* b: the next float up, which crosses each threshold once */
            b.pixels[i] = x > 0 && x < 1 ? nextafterf(x, 2) : x;
        }
        CHECK_STATUS(rt_image_write_ppm_stream(&a, f, encs[e]), RT_OK);
        rewind(f);
        CHECK(fgets(header, sizeof header, f) && fgets(header, sizeof header, f) && fgets(header, sizeof header, f));
        CHECK(fread(bytes, 1, (size_t)W * H * 3, f) == (size_t)W * H * 3);
        fclose(f);
        for (i = 0; i < (size_t)W * H * 3; i++)
            bad += bytes[i] != rt_encode_8bit(a.pixels[i], encs[e]);
        CHECK(bad == 0);
        if (bad)
            printf("  %s: %lu of %lu bytes differ from rt_encode_8bit\n", encs[e] == RT_ENCODING_SRGB ? "srgb" : "linear",
                   (unsigned long)bad, (unsigned long)n);
        for (i = 0; i < (size_t)W * H; i++) {
            int c, any = 0;
            for (c = 0; c < 3; c++) {
                int d = rt_encode_8bit(a.pixels[3 * i + c], encs[e]) != rt_encode_8bit(b.pixels[3 * i + c], encs[e]);
                differ8 += (size_t)d;
                any |= d;
            }
            pixels_differ8 += (size_t)any;
        }
        CHECK(differ8 >= 255); /* the sweep straddles every threshold */
        CHECK_STATUS(rt_image_compare(&a, &b, encs[e], &diff), RT_OK);
        CHECK(diff.differing_8bit == (long)pixels_differ8);
        rt_image_free(&a);
        rt_image_free(&b);
    }
    free(v);
    free(bytes);
}

int main(void)
{
    RUN(test_image_create_gives_a_black_image_and_rejects_bad_sizes);
    RUN(test_ppm_bytes_are_p6_header_then_rgb_rows_from_the_top);
    RUN(test_ppm_written_and_read_back_is_bit_exact);
    RUN(test_srgb_ppm_stores_the_codes_whose_decodings_were_written);
    RUN(test_ppm_clamps_to_0_1_and_writes_nan_as_0);
    RUN(test_pfm_bytes_are_pf_header_then_little_endian_rows_from_the_bottom);
    RUN(test_pfm_written_and_read_back_is_bit_exact);
    RUN(test_a_tile_records_its_place_in_a_header_comment_and_reads_it_back);
    RUN(test_crop_comments_that_do_not_fit_are_refused_and_others_are_skipped);
    RUN(test_a_place_the_tile_does_not_fit_is_not_written);
    RUN(test_big_endian_pfm_reads_correctly);
    RUN(test_greyscale_pfm_fills_all_three_channels);
    RUN(test_ascii_p3_with_comments_reads_code_over_maxval);
    RUN(test_16_bit_p6_reads_big_endian_samples);
    RUN(test_malformed_files_are_rejected_without_pixels);
    RUN(test_16_bit_sample_above_maxval_is_rejected);
    RUN(test_huge_sizes_are_too_large_and_allocate_nothing);
    RUN(test_truncated_ascii_ppm_is_a_format_error_even_when_memory_is_short);
    RUN(test_every_truncation_of_a_valid_file_is_rejected);
    RUN(test_randomly_corrupted_files_decode_or_fail_cleanly);
    RUN(test_write_into_a_missing_directory_is_an_io_error_and_leaves_no_file);
    RUN(test_failed_write_keeps_the_previous_file);
    RUN(test_stream_writer_reports_a_failed_write_as_io_error);
    RUN(test_reading_a_missing_file_is_an_io_error);
    RUN(test_8_bit_encodings_round_trip_every_code);
    RUN(test_srgb_decoding_follows_the_srgb_curve);
    RUN(test_8_bit_encoding_clamps_and_maps_nan_to_0);
    RUN(test_image_compared_with_itself_has_zero_difference);
    RUN(test_image_compare_of_a_known_difference);
    RUN(test_read_limit_accepts_max_bytes_and_refuses_one_more);
    RUN(test_a_file_not_starting_like_an_image_is_refused_at_once);
    RUN(test_nan_and_inf_samples_are_counted_and_never_compare_equal);
    RUN(test_ppm_bytes_equal_rt_encode_8bit_over_a_dense_sweep);
    return check_summary("test_image");
}
