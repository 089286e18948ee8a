/* The option parser: a small table-driven long/short option reader, so that
 * it behaves the same everywhere and can be fuzzed (getopt_long keeps global
 * state and prints its own messages). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "raytrace.h"
#include "escape.h"
#include "options.h"

#define RT_CLI_MAX_FRAMES 1000000000
#define RT_CLI_MAX_PATTERN_WIDTH 64
/* Sizes of the escaped copies of a value and of a path shown in a message. */
#define RT_CLI_VALUE_SHOWN 164

enum {
    OPT_OUTPUT, OPT_WIDTH, OPT_HEIGHT, OPT_SPP, OPT_DEPTH, OPT_FRESNEL, OPT_FRAMES, OPT_DT,
    OPT_FORMAT, OPT_LINEAR, OPT_SRGB, OPT_STATS, OPT_QUIET, OPT_HELP, OPT_VERSION, OPT_AA,
    OPT_AA_THRESHOLD, OPT_AA_DEPTH, OPT_CUTOFF, OPT_MAX_INPUT, OPT_CROP, OPT_FRAME_RANGE, OPT_SEED,
    OPT_BIT_DEPTH
};

typedef struct option {
    const char *name; /* long form, without "--" */
    char short_name;  /* 0: none */
    int has_arg;
    int id;
    int in_compare;   /* also accepted after "compare" */
    int in_stitch;    /* also accepted after "stitch" */
} option;

static const option table[] = {
    { "output", 'o', 1, OPT_OUTPUT, 0, 1 },
    { "width", 'W', 1, OPT_WIDTH, 0, 0 },
    { "height", 'H', 1, OPT_HEIGHT, 0, 0 },
    { "spp", 0, 1, OPT_SPP, 0, 0 },
    { "seed", 0, 1, OPT_SEED, 0, 0 },
    { "depth", 0, 1, OPT_DEPTH, 0, 0 },
    { "fresnel", 0, 1, OPT_FRESNEL, 0, 0 },
    { "aa", 0, 1, OPT_AA, 0, 0 },
    { "aa-threshold", 0, 1, OPT_AA_THRESHOLD, 0, 0 },
    { "aa-depth", 0, 1, OPT_AA_DEPTH, 0, 0 },
    { "cutoff", 0, 1, OPT_CUTOFF, 0, 0 },
    { "frames", 0, 1, OPT_FRAMES, 0, 0 },
    { "frame-range", 0, 1, OPT_FRAME_RANGE, 0, 0 },
    { "crop", 0, 1, OPT_CROP, 0, 0 },
    { "dt", 0, 1, OPT_DT, 0, 0 },
    { "format", 0, 1, OPT_FORMAT, 0, 0 },
    { "bit-depth", 0, 1, OPT_BIT_DEPTH, 0, 0 },
    { "linear", 0, 0, OPT_LINEAR, 1, 0 },
    { "srgb", 0, 0, OPT_SRGB, 1, 0 },
    { "stats", 0, 0, OPT_STATS, 0, 0 },
    { "quiet", 'q', 0, OPT_QUIET, 0, 1 },
    { "help", 'h', 0, OPT_HELP, 1, 1 },
    { "version", 0, 0, OPT_VERSION, 1, 1 },
    { "max-input", 0, 1, OPT_MAX_INPUT, 1, 1 },
};
#define RT_CLI_TABLE_SIZE (sizeof table / sizeof table[0])

/* In two parts: C99 promises string literals of 4095 bytes only. */
static const char help_options[] =
    "Usage: raytrace-cli [options] [SCENE]\n"
    "       raytrace-cli compare [--linear|--srgb] [--max-input BYTES] A B\n"
    "       raytrace-cli stitch -o OUT [--max-input BYTES] TILE...\n"
    "\n"
    "Renders SCENE (a scene file, - for standard input; without one, the\n"
    "embedded seed scene) to PPM, PNG or PFM images. Options override the\n"
    "scene's `image` and `render` lines.\n"
    "\n"
    "  -o, --output PATH    output file (default out.ppm), - for standard\n"
    "                       output; taken literally for one frame; with\n"
    "                       --frames N > 1, PATH must hold one %d, %Nd or\n"
    "                       %0Nd for the frame number 0..N-1 (%% is a percent\n"
    "                       sign): f%04d.ppm\n"
    "  -W, --width N        image width in pixels, 1..65536\n"
    "                       (default: the scene's, else 640)\n"
    "  -H, --height N       image height in pixels, 1..65536\n"
    "                       (default: the scene's, else 480)\n"
    "      --spp N          samples per pixel, 1..65536: 1 is the pixel centre,\n"
    "                       more are stratified (default: the scene's, else 1)\n"
    "      --seed N         the sample sequence, 0..4294967295: another N\n"
    "                       jitters the samples otherwise (default 0)\n"
    "      --depth N        maximum recursion depth, 0..64\n"
    "                       (default: the scene's, else 5)\n"
    "      --fresnel MODEL  schlick or exact (default: the scene's, else schlick)\n"
    "      --aa MODE        stratified (--spp samples per pixel) or adaptive\n"
    "                       (pixel corners, subdivided where they differ)\n"
    "                       (default stratified)\n"
    "      --aa-threshold T adaptive: split where corners differ by more than\n"
    "                       T in a channel (default 0.1)\n"
    "      --aa-depth N     adaptive: at most N halvings, 0..8 (default 2)\n"
    "      --cutoff W       do not trace rays of weight below W, 0..1; 0 traces\n"
    "                       every branch (default 1e-05)\n"
    "      --frames N       frames of the orbiting camera (default 1)\n"
    "      --frame-range FIRST-LAST\n"
    "                       render only frames FIRST..LAST of the N, numbered\n"
    "                       and named as in the whole run\n"
    "      --crop X,Y,W,H   render the W x H pixels at X,Y of the image: a tile\n"
    "                       for stitch, its place in a header comment\n"
    "      --dt RADIANS     frame k shows the file's camera orbited by k*dt\n"
    "                       about the up axis through lookat\n"
    "                       (default 2*pi/N: one full turn over the frames)\n"
    "      --format FORMAT  ppm (8-bit binary P6), png (8-bit, or 16-bit with\n"
    "                       --bit-depth 16) or pfm (linear floats) (default:\n"
    "                       from PATH's extension, .ppm, .png or .pfm in any\n"
    "                       case, else ppm; a PATH ending in another image\n"
    "                       format's extension, such as .jpg, is refused\n"
    "                       without it)\n"
    "      --bit-depth N    PNG only: 8 (default) or 16 bits a channel; 16 is\n"
    "                       linear, round(65535 v), so not with --srgb\n"
    "      --linear         8-bit PPM and PNG codes are round(255 v)\n"
    "      --srgb           8-bit PPM and PNG codes use the sRGB curve\n"
    "                       (default: the scene's encoding, else srgb;\n"
    "                       the seed scene asks for linear)\n"
    "      --stats          print render statistics to stdout when done,\n"
    "                       one \"name: value\" per line\n"
    "  -q, --quiet          no progress bar (it is shown only when stderr is\n"
    "                       a terminal)\n"
    "      --max-input BYTES\n"
    "                       read at most BYTES of a scene file or a compared\n"
    "                       image (K, M, G: KiB, MiB, GiB); a longer input is\n"
    "                       an error, exit 2 (default: more than any valid\n"
    "                       input needs; for images 1.5G + 64K)\n"
    "  -h, --help           print this help and exit\n"
    "      --version        print the version and exit\n"
    "Values may also be given as --name=VALUE or -W640; -- ends the options.\n";

static const char help_rules[] =
    "\n"
    "stitch -o OUT TILE... joins the --crop tiles of one image, which must\n"
    "cover it exactly, into OUT (PPM or PFM, as the tiles): the same bytes as\n"
    "rendering it whole.\n"
    "\n"
    "compare A B reads two PPM or PFM images of the same size and prints rmse,\n"
    "psnr, max_abs, differing, differing_8bit (pixels whose 8-bit codes differ\n"
    "under --linear, the default, or --srgb), pixels, nonfinite_a and\n"
    "nonfinite_b (NaN or infinite samples), one \"name: value\" per line (a\n"
    "scene file named compare is given as ./compare). An image holding NaN or\n"
    "infinity matches nothing: rmse and max_abs are inf, psnr -inf, exit 1.\n"
    "\n"
    "A frame goes to a new temporary file \".NAME.tmp.XXXXXX\" beside its\n"
    "target, renamed into place once complete; a symlink is followed (the link\n"
    "stays), an existing file keeps its permissions, and a FIFO, device or\n"
    "terminal is written directly. A directory, a write-protected file, a name\n"
    "too long or a file that cannot be replaced is refused before rendering.\n"
    "SIGINT, SIGTERM or SIGHUP stop any run within milliseconds: the\n"
    "unfinished frame leaves no file, finished frames are kept, and\n"
    "raytrace-cli then dies of that signal (shell status 130, 143, 129). An\n"
    "ignored SIGHUP (nohup) stays ignored.\n"
    "\n"
    "Exit status: 0 success, 1 runtime failure (I/O, memory; for compare, an\n"
    "image holding NaN or infinity), 2 usage error, input beyond --max-input\n"
    "or scene error (reported as FILE:LINE:COLUMN: message).\n";

const char *rt_cli_help_text(int part)
{
    return part == 0 ? help_options : part == 1 ? help_rules : NULL;
}

static int fail(char *err, size_t n, const char *fmt, ...)
{
    va_list ap;
    if (!err || n == 0)
        return -1;
    va_start(ap, fmt);
    (void)vsnprintf(err, n, fmt, ap);
    va_end(ap);
    return -1;
}

/* A decimal integer with an optional minus sign and nothing else around it;
 * values beyond [lo, hi] (overflowing ones included) are out of range. */
static int parse_int(const char *opt, const char *s, int lo, int hi, int *out, char *err,
                            size_t n)
{
    const char *p = s;
    char shown[RT_CLI_VALUE_SHOWN];
    long v = 0;
    int neg = 0, big = 0;
    rt_cli_escape(s, shown, sizeof shown);
    if (*p == '-') {
        neg = 1;
        p++;
    }
    if (*p < '0' || *p > '9')
        return fail(err, n, "%s: expected an integer, found '%s'", opt, shown);
    for (; *p >= '0' && *p <= '9'; p++) {
        v = v * 10 + (*p - '0');
        if (v > 1000000000L) {
            big = 1;
            v = 1000000000L;
        }
    }
    if (*p != '\0')
        return fail(err, n, "%s: expected an integer, found '%s'", opt, shown);
    if (neg)
        v = -v;
    if (big || v < lo || v > hi)
        return fail(err, n, "%s: expected an integer from %d to %d, found '%s'", opt, lo,
                           hi, shown);
    *out = (int)v;
    return 0;
}

/* count integers separated by sep ("X,Y,W,H", "FIRST-LAST"), the i-th,
 * called names[i], in lo[i] .. hi[i]; form shows them all. */
static int parse_ints(const char *opt, const char *s, char sep, int count, const int *lo, const int *hi,
                      const char *const *names, const char *form, int *out, char *err, size_t n)
{
    char shown[RT_CLI_VALUE_SHOWN], piece[16];
    const char *p = s;
    int i;
    rt_cli_escape(s, shown, sizeof shown);
    for (i = 0; i < count; i++) {
        const char *end = i + 1 < count ? strchr(p, sep) : p + strlen(p);
        size_t len = end ? (size_t)(end - p) : 0;
        if (!end || len == 0 || len >= sizeof piece || memchr(p, sep, len))
            return fail(err, n, "%s: expected %s, found '%s'", opt, form, shown);
        memcpy(piece, p, len);
        piece[len] = '\0';
        if (parse_int(opt, piece, lo[i], hi[i], &out[i], NULL, 0) != 0)
            return fail(err, n, "%s: %s must be an integer from %d to %d, found '%s'", opt, names[i], lo[i], hi[i],
                        shown);
        p = end + (i + 1 < count);
    }
    return 0;
}

/* A decimal integer from 0 to 4294967295, digits only. */
static int parse_u32(const char *opt, const char *s, unsigned long *out, char *err, size_t n)
{
    char shown[RT_CLI_VALUE_SHOWN];
    unsigned long v = 0;
    const char *p = s;
    int big = 0;
    rt_cli_escape(s, shown, sizeof shown);
    if (*p < '0' || *p > '9')
        return fail(err, n, "%s: expected an integer from 0 to 4294967295, found '%s'", opt, shown);
    for (; *p >= '0' && *p <= '9'; p++) {
        /* checked before it is computed: unsigned long may be 32 bits */
        big |= v > (4294967295UL - (unsigned long)(*p - '0')) / 10;
        v = big ? 4294967295UL : v * 10 + (unsigned long)(*p - '0');
    }
    if (*p != '\0' || big)
        return fail(err, n, "%s: expected an integer from 0 to 4294967295, found '%s'", opt, shown);
    *out = v;
    return 0;
}

/* A finite number in C syntax (strtod's), with nothing around it. */
static int parse_double(const char *opt, const char *s, double *out, char *err, size_t n)
{
    char *end, shown[RT_CLI_VALUE_SHOWN];
    double v;
    rt_cli_escape(s, shown, sizeof shown);
    /* strtod would skip leading white space; "nan" and "inf" are refused below */
    if (*s == '\0' || !(*s == '-' || *s == '+' || *s == '.' || (*s >= '0' && *s <= '9')))
        return fail(err, n, "%s: expected a number, found '%s'", opt, shown);
    v = strtod(s, &end);
    if (*end != '\0')
        return fail(err, n, "%s: expected a number, found '%s'", opt, shown);
    if (!isfinite(v))
        return fail(err, n, "%s: expected a finite number, found '%s'", opt, shown);
    *out = v;
    return 0;
}

/* A byte count: decimal digits, then optionally K, M or G (KiB, MiB, GiB,
 * either case), from 1 to SIZE_MAX. */
static int parse_size(const char *opt, const char *s, size_t *out, char *err, size_t n)
{
    const char *p = s;
    char shown[RT_CLI_VALUE_SHOWN];
    size_t v = 0, unit = 1;
    int big = 0;
    rt_cli_escape(s, shown, sizeof shown);
    if (*p < '0' || *p > '9')
        return fail(err, n, "%s: expected a size in bytes (such as 4096, 64K, 512M or 2G), found '%s'",
                           opt, shown);
    for (; *p >= '0' && *p <= '9'; p++) {
        big |= v > ((size_t)-1 - (size_t)(*p - '0')) / 10;
        v = v * 10 + (size_t)(*p - '0');
    }
    if (*p == 'K' || *p == 'k')
        unit = (size_t)1 << 10;
    else if (*p == 'M' || *p == 'm')
        unit = (size_t)1 << 20;
    else if (*p == 'G' || *p == 'g')
        unit = (size_t)1 << 30;
    if (unit > 1)
        p++;
    if (*p != '\0')
        return fail(err, n, "%s: expected a size in bytes (such as 4096, 64K, 512M or 2G), found '%s'",
                           opt, shown);
    if (big || v > (size_t)-1 / unit || v == 0)
        return fail(err, n, "%s: expected a size from 1 to %zu bytes, found '%s'", opt,
                           (size_t)-1, shown);
    *out = v * unit;
    return 0;
}

/* "output pattern 'PATTERN': why", with the pattern escaped. */
static int pattern_fail(char *err, size_t n, const char *pattern, const char *why)
{
    char shown[RT_CLI_PATH_SHOWN];
    return fail(err, n, "output pattern '%s': %s", rt_cli_escape(pattern, shown, sizeof shown),
                       why);
}

int rt_cli_pattern_check(const char *pattern, char *err, size_t n)
{
    const char *p;
    int conversions = 0;
    for (p = pattern; *p; p++) {
        int width = 0;
        const char *start = p;
        if (*p != '%')
            continue;
        p++;
        if (*p == '%')
            continue;
        while (*p == '0')
            p++;
        for (; *p >= '0' && *p <= '9'; p++)
            if ((width = width * 10 + (*p - '0')) > RT_CLI_MAX_PATTERN_WIDTH) {
                char why[64];
                snprintf(why, sizeof why, "width above %d in '%%...'", RT_CLI_MAX_PATTERN_WIDTH);
                return pattern_fail(err, n, pattern, why);
            }
        if (*p != 'd') {
            char conv[24], shown[4 * sizeof conv], why[sizeof shown + 128];
            size_t len = (size_t)(p - start + 1);
            if (*p == '\0')
                return pattern_fail(err, n, pattern,
                                           "lone '%' at the end (write %% for a percent sign)");
            /* the conversion up to its bad byte, cut after a few of its zeros */
            if (len > sizeof conv - 1)
                len = sizeof conv - 1;
            memcpy(conv, start, len);
            conv[len] = '\0';
            snprintf(why, sizeof why,
                     "'%s' is not an integer conversion (allowed: %%d, %%Nd, %%0Nd, and %%%% for a "
                     "percent sign)", rt_cli_escape(conv, shown, sizeof shown));
            return pattern_fail(err, n, pattern, why);
        }
        if (++conversions > 1)
            return pattern_fail(err, n, pattern,
                                       "more than one % conversion (write %% for a percent sign)");
    }
    return conversions;
}

/* Walks a checked pattern, calling back with each literal run and with the
 * text of the frame number; shared by the length and format functions. */
typedef struct sink {
    char *buf;
    size_t n, len;
} sink;

static void sink_put(sink *s, const char *text, size_t len)
{
    size_t i;
    for (i = 0; i < len; i++, s->len++)
        if (s->buf && s->len + 1 < s->n)
            s->buf[s->len] = text[i];
}

static void pattern_expand(const char *pattern, int frame, sink *s)
{
    const char *p;
    for (p = pattern; *p; p++) {
        char num[RT_CLI_MAX_PATTERN_WIDTH + 16];
        int zero = 0, width = 0, len;
        if (*p != '%') {
            sink_put(s, p, 1);
            continue;
        }
        p++;
        if (*p == '%' || *p == '\0') {
            sink_put(s, "%", 1);
            if (*p == '\0')
                break;
            continue;
        }
        while (*p == '0') {
            zero = 1;
            p++;
        }
        for (; *p >= '0' && *p <= '9'; p++)
            if (width <= RT_CLI_MAX_PATTERN_WIDTH)
                width = width * 10 + (*p - '0');
        if (width > RT_CLI_MAX_PATTERN_WIDTH)
            width = RT_CLI_MAX_PATTERN_WIDTH;
        len = zero ? snprintf(num, sizeof num, "%0*d", width, frame)
                   : snprintf(num, sizeof num, "%*d", width, frame);
        if (len > 0)
            sink_put(s, num, (size_t)len < sizeof num ? (size_t)len : sizeof num - 1);
        if (*p == '\0')
            break;
    }
    if (s->buf && s->n > 0)
        s->buf[s->len < s->n ? s->len : s->n - 1] = '\0';
}

size_t rt_cli_pattern_length(const char *pattern, int frame)
{
    sink s = { NULL, 0, 0 };
    pattern_expand(pattern, frame, &s);
    return s.len;
}

void rt_cli_pattern_format(const char *pattern, int frame, char *buf, size_t n)
{
    sink s;
    s.buf = buf;
    s.n = n;
    s.len = 0;
    pattern_expand(pattern, frame, &s);
}

/* The extension of the path's last name (after its last '.', which is not
 * the name's first byte), or NULL. */
static const char *extension_of(const char *path)
{
    const char *slash = strrchr(path, '/'), *name = slash ? slash + 1 : path, *dot = strrchr(name, '.');
    return dot && dot != name ? dot + 1 : NULL;
}

/* True if ext is name (lower case), compared without case. */
static int extension_is(const char *ext, const char *name)
{
    size_t k;
    for (k = 0; ext && name[k] && (ext[k] | 0x20) == name[k]; k++)
        ;
    return ext && name[k] == '\0' && ext[k] == '\0';
}

/* True if ext names an image format other than PPM, PNG and PFM (which the
 * CLI cannot write), compared without case. */
static int foreign_image_extension(const char *ext)
{
    static const char *const names[] = {"jpg", "jpeg", "exr", "tif", "tiff", "bmp", "gif", "webp",
                                        "hdr", "tga", "avif", "heic", "jxl", "pgm", "pbm", "pam"};
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; i++)
        if (extension_is(ext, names[i]))
            return 1;
    return 0;
}

/* Applies one option; value is NULL for those without an argument. */
static int apply(rt_cli_options *o, const option *opt, const char *value, char *err,
                        size_t n)
{
    char name[32], shown[RT_CLI_VALUE_SHOWN];
    snprintf(name, sizeof name, "--%s", opt->name);
    switch (opt->id) {
    case OPT_LINEAR: o->encoding = RT_ENCODING_LINEAR; return 0;
    case OPT_SRGB: o->encoding = RT_ENCODING_SRGB; return 0;
    case OPT_STATS: o->stats = 1; return 0;
    case OPT_QUIET: o->quiet = 1; return 0;
    case OPT_HELP: o->mode = RT_CLI_HELP; return 0;
    case OPT_VERSION: o->mode = RT_CLI_VERSION; return 0;
    default: break;
    }
    /* every other option takes a value */
    if (!value)
        return fail(err, n, "option '%s' needs an argument", name);
    rt_cli_escape(value, shown, sizeof shown);
    switch (opt->id) {
    case OPT_OUTPUT:
        o->output = value;
        return 0;
    case OPT_WIDTH: return parse_int(name, value, 1, RT_IMAGE_MAX_SIDE, &o->width, err, n);
    case OPT_HEIGHT: return parse_int(name, value, 1, RT_IMAGE_MAX_SIDE, &o->height, err, n);
    case OPT_SPP: return parse_int(name, value, 1, RT_MAX_SPP, &o->spp, err, n);
    case OPT_SEED:
        o->have_seed = 1;
        return parse_u32(name, value, &o->seed, err, n);
    case OPT_DEPTH: return parse_int(name, value, 0, RT_MAX_DEPTH_LIMIT, &o->depth, err, n);
    case OPT_FRAMES: return parse_int(name, value, 1, RT_CLI_MAX_FRAMES, &o->frames, err, n);
    case OPT_DT:
        o->have_dt = 1;
        return parse_double(name, value, &o->dt, err, n);
    case OPT_MAX_INPUT: return parse_size(name, value, &o->max_input, err, n);
    case OPT_CROP: {
        static const int lo[4] = {0, 0, 1, 1};
        static const int hi[4] = {RT_IMAGE_MAX_SIDE - 1, RT_IMAGE_MAX_SIDE - 1, RT_IMAGE_MAX_SIDE, RT_IMAGE_MAX_SIDE};
        static const char *const names[4] = {"X", "Y", "W", "H"};
        o->have_crop = 1;
        return parse_ints(name, value, ',', 4, lo, hi, names, "X,Y,W,H (the corner and size, in pixels)", o->crop,
                          err, n);
    }
    case OPT_FRAME_RANGE: {
        static const int lo[2] = {0, 0}, hi[2] = {RT_CLI_MAX_FRAMES - 1, RT_CLI_MAX_FRAMES - 1};
        int r[2] = {0, 0};
        static const char *const names[2] = {"FIRST", "LAST"};
        if (parse_ints(name, value, '-', 2, lo, hi, names, "FIRST-LAST (frame numbers from 0)", r, err, n) != 0)
            return -1;
        if (r[0] > r[1])
            return fail(err, n, "%s: the first frame comes after the last, in '%s'", name, shown);
        o->first_frame = r[0], o->last_frame = r[1];
        return 0;
    }
    case OPT_AA_DEPTH: return parse_int(name, value, 0, RT_MAX_AA_DEPTH, &o->aa_depth, err, n);
    case OPT_AA_THRESHOLD:
        o->have_aa_threshold = 1;
        if (parse_double(name, value, &o->aa_threshold, err, n) != 0)
            return -1;
        if (!(o->aa_threshold >= 0))
            return fail(err, n, "%s: expected a number >= 0, found '%s'", name, shown);
        return 0;
    case OPT_CUTOFF:
        o->have_cutoff = 1;
        if (parse_double(name, value, &o->cutoff, err, n) != 0)
            return -1;
        if (!(o->cutoff >= 0 && o->cutoff <= 1))
            return fail(err, n, "%s: expected a number from 0 to 1, found '%s'", name,
                               shown);
        return 0;
    case OPT_AA:
        if (strcmp(value, "stratified") == 0)
            o->aa = RT_AA_STRATIFIED;
        else if (strcmp(value, "adaptive") == 0)
            o->aa = RT_AA_ADAPTIVE;
        else
            return fail(err, n, "--aa: expected stratified or adaptive, found '%s'",
                               shown);
        return 0;
    case OPT_FRESNEL:
        if (strcmp(value, "schlick") == 0)
            o->fresnel = RT_FRESNEL_SCHLICK;
        else if (strcmp(value, "exact") == 0)
            o->fresnel = RT_FRESNEL_EXACT;
        else
            return fail(err, n, "--fresnel: expected schlick or exact, found '%s'", shown);
        return 0;
    case OPT_BIT_DEPTH:
        if (strcmp(value, "8") == 0)
            o->bit_depth = 8;
        else if (strcmp(value, "16") == 0)
            o->bit_depth = 16;
        else
            return fail(err, n, "--bit-depth: expected 8 or 16, found '%s'", shown);
        return 0;
    case OPT_FORMAT:
        if (strcmp(value, "ppm") == 0)
            o->format = RT_CLI_FORMAT_PPM;
        else if (strcmp(value, "png") == 0)
            o->format = RT_CLI_FORMAT_PNG;
        else if (strcmp(value, "pfm") == 0)
            o->format = RT_CLI_FORMAT_PFM;
        else
            return fail(err, n, "--format: expected ppm, png or pfm, found '%s'", shown);
        return 1; /* tells the caller the format was given */
    }
    return fail(err, n, "internal error: unhandled option");
}

static const option *find_long(const char *name, size_t len)
{
    size_t i;
    for (i = 0; i < RT_CLI_TABLE_SIZE; i++)
        if (strlen(table[i].name) == len && memcmp(table[i].name, name, len) == 0)
            return &table[i];
    return NULL;
}

static const option *find_short(char c)
{
    size_t i;
    for (i = 0; i < RT_CLI_TABLE_SIZE; i++)
        if (table[i].short_name == c)
            return &table[i];
    return NULL;
}

static void options_default(rt_cli_options *o)
{
    memset(o, 0, sizeof *o);
    o->mode = RT_CLI_RENDER;
    o->scene = NULL;
    o->output = "out.ppm";
    o->width = o->height = o->spp = o->depth = o->fresnel = o->encoding = -1;
    o->aa = o->aa_depth = -1;
    o->frames = 1;
    o->first_frame = 0;
    o->last_frame = -1; /* all */
    o->have_dt = 0;
    o->dt = 0;
    o->format = RT_CLI_FORMAT_PPM;
}

int rt_cli_output_is_pattern(const rt_cli_options *o)
{
    return o->frames > 1 && strcmp(o->output, "-") != 0;
}

/* --bit-depth, once the format is known: PNG only; 16 bits are linear. */
static int bit_depth_finish(rt_cli_options *o, char *err, size_t n)
{
    if (o->bit_depth == 0)
        return 0;
    if (o->format != RT_CLI_FORMAT_PNG)
        return fail(err, n, "--bit-depth %d: only PNG output has a choice of bit depth (give --format png or a .png "
                            "output)", o->bit_depth);
    if (o->bit_depth == 16 && o->encoding == RT_ENCODING_SRGB)
        return fail(err, n, "--bit-depth 16 writes linear codes, round(65535 v); --srgb is for 8-bit output");
    if (o->bit_depth == 16)
        o->format = RT_CLI_FORMAT_PNG16;
    return 0;
}

/* Checks what only makes sense once every option is known. */
static int finish(rt_cli_options *o, int format_given, char *err, size_t n)
{
    int conv;
    if (o->mode == RT_CLI_COMPARE)
        return 0;
    if (o->output[0] == '\0')
        return fail(err, n, "--output: empty path");
    if (o->mode == RT_CLI_STITCH) {
        /* a tile's codes do not say which curve made them (PNG records it) */
        const char *ext = extension_of(o->output);
        if (extension_is(ext, "png") || foreign_image_extension(ext)) {
            char shown[RT_CLI_PATH_SHOWN];
            return fail(err, n,
                        "--output '%s': stitch writes the tiles' own format, PPM or PFM, not .%s; name the "
                        "output .ppm or .pfm, or render the whole image to PNG",
                        rt_cli_escape(o->output, shown, sizeof shown), ext);
        }
        return 0;
    }
    if (o->last_frame < 0)
        o->last_frame = o->frames - 1;
    else if (o->last_frame >= o->frames)
        return fail(err, n, "--frame-range %d-%d: the run has %d frame%s (0-%d); give --frames N", o->first_frame,
                    o->last_frame, o->frames, o->frames == 1 ? "" : "s", o->frames - 1);
    /* one frame's path, and "-", are literal */
    if (!rt_cli_output_is_pattern(o))
        conv = 1;
    else if ((conv = rt_cli_pattern_check(o->output, err, n)) < 0)
        return -1;
    if (conv == 0) {
        char shown[RT_CLI_PATH_SHOWN];
        return fail(err, n,
                           "--frames %d needs a frame number in the output path, such as "
                           "frame%%04d.ppm (found '%s')", o->frames,
                           rt_cli_escape(o->output, shown, sizeof shown));
    }
    if (!format_given && foreign_image_extension(extension_of(o->output))) {
        char shown[RT_CLI_PATH_SHOWN];
        return fail(err, n,
                    "--output '%s': raytrace-cli writes PPM (.ppm), PNG (.png) and PFM (.pfm) images, not .%s; "
                    "give another name, or --format ppm, png or pfm to write one under this name",
                    rt_cli_escape(o->output, shown, sizeof shown), extension_of(o->output));
    }
    if (!format_given)
        o->format = extension_is(extension_of(o->output), "pfm")   ? RT_CLI_FORMAT_PFM
                    : extension_is(extension_of(o->output), "png") ? RT_CLI_FORMAT_PNG
                                                                   : RT_CLI_FORMAT_PPM;
    return bit_depth_finish(o, err, n);
}

/* The mode's name in messages ("compare: "), or "" for a render. */
static const char *mode_prefix(const rt_cli_options *o)
{
    return o->mode == RT_CLI_COMPARE ? "compare: " : o->mode == RT_CLI_STITCH ? "stitch: " : "";
}

/* Whether opt is accepted in o's mode. */
static int accepted(const rt_cli_options *o, const option *opt)
{
    return opt && (o->mode == RT_CLI_COMPARE ? opt->in_compare : o->mode == RT_CLI_STITCH ? opt->in_stitch : 1);
}

int rt_cli_parse_args(int argc, char *const argv[], rt_cli_options *o, char *err, size_t n)
{
    int i = 1, positional = 0, only_positional = 0, format_given = 0, output_given = 0, last_tile = -1;
    const char *pos[2] = { NULL, NULL };
    options_default(o);
    if (err && n > 0)
        err[0] = '\0';
    if (argc > 1 && argv[1] && strcmp(argv[1], "compare") == 0) {
        o->mode = RT_CLI_COMPARE;
        i = 2;
    } else if (argc > 1 && argv[1] && strcmp(argv[1], "stitch") == 0) {
        o->mode = RT_CLI_STITCH;
        i = 2;
    }
    for (; i < argc && argv[i]; i++) {
        const char *arg = argv[i];
        char shown[RT_CLI_PATH_SHOWN];
        if (only_positional || arg[0] != '-' || arg[1] == '\0') {
            if (o->mode == RT_CLI_STITCH) {
                if (o->n_tiles == 0)
                    o->tiles = argv + i;
                else if (last_tile != i - 1)
                    return fail(err, n, "stitch: give the tiles together, the options before or after them "
                                        "(found '%s' after an option)", rt_cli_escape(arg, shown, sizeof shown));
                o->n_tiles++;
                last_tile = i;
                continue;
            }
            if (positional >= (o->mode == RT_CLI_COMPARE ? 2 : 1))
                return fail(err, n, o->mode == RT_CLI_COMPARE
                                               ? "compare takes two images; extra argument '%s'"
                                               : "only one scene file may be given; extra "
                                                 "argument '%s'",
                                   rt_cli_escape(arg, shown, sizeof shown));
            pos[positional++] = arg;
            continue;
        }
        if (strcmp(arg, "--") == 0) {
            only_positional = 1;
            continue;
        }
        if (arg[1] == '-') {
            const char *name = arg + 2, *eq = strchr(name, '=');
            size_t len = eq ? (size_t)(eq - name) : strlen(name);
            const option *opt = find_long(name, len);
            const char *value = eq ? eq + 1 : NULL;
            int r;
            if (!accepted(o, opt)) {
                char given[61];
                len = len > 60 ? 60 : len;
                memcpy(given, name, len);
                given[len] = '\0';
                return fail(err, n, "%sunknown option '--%s'", mode_prefix(o),
                                   rt_cli_escape(given, shown, sizeof shown));
            }
            if (!opt->has_arg && value)
                return fail(err, n, "option '--%s' takes no argument", opt->name);
            if (opt->has_arg && !value) {
                if (i + 1 >= argc || !argv[i + 1])
                    return fail(err, n, "option '--%s' needs an argument", opt->name);
                value = argv[++i];
            }
            if ((r = apply(o, opt, value, err, n)) < 0)
                return -1;
            format_given |= r;
            output_given |= opt->id == OPT_OUTPUT;
            if (o->mode == RT_CLI_HELP || o->mode == RT_CLI_VERSION)
                return 0;
            continue;
        }
        /* one or more short options: -q, -qh, -W64, -W 64 */
        for (arg++; *arg; arg++) {
            const option *opt = find_short(*arg);
            const char *value = NULL;
            int r;
            if (!accepted(o, opt)) {
                char given[2];
                given[0] = *arg;
                given[1] = '\0';
                return fail(err, n, "%sunknown option '-%s'", mode_prefix(o),
                                   rt_cli_escape(given, shown, sizeof shown));
            }
            if (opt->has_arg) {
                if (arg[1] != '\0')
                    value = arg + 1;
                else if (i + 1 < argc && argv[i + 1])
                    value = argv[++i];
                else
                    return fail(err, n, "option '-%c' needs an argument", *arg);
            }
            if ((r = apply(o, opt, value, err, n)) < 0)
                return -1;
            format_given |= r;
            output_given |= opt->id == OPT_OUTPUT;
            if (o->mode == RT_CLI_HELP || o->mode == RT_CLI_VERSION)
                return 0;
            if (opt->has_arg)
                break;
        }
    }
    if (o->mode == RT_CLI_STITCH) {
        if (!output_given)
            return fail(err, n, "stitch needs the output: raytrace-cli stitch -o OUT TILE...");
        if (o->n_tiles == 0)
            return fail(err, n, "stitch needs the tiles: raytrace-cli stitch -o OUT TILE...");
    } else if (o->mode == RT_CLI_COMPARE) {
        if (positional != 2)
            return fail(err, n, "compare needs two images: raytrace-cli compare A B");
        o->compare[0] = pos[0];
        o->compare[1] = pos[1];
    } else {
        o->scene = pos[0];
    }
    return finish(o, format_given, err, n);
}
