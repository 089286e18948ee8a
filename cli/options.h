/* The command line of raytrace-cli, parsed by a pure function.
 *
 * rt_cli_parse_args never prints, exits, allocates or touches the file
 * system: it only reads argv and fills a struct, so tests and a fuzzer can
 * drive it. Checks that need the file system (does the scene exist, does the
 * output directory exist) are done by the caller. */
#ifndef RT_CLI_OPTIONS_H
#define RT_CLI_OPTIONS_H

#include <stddef.h>

typedef enum rt_cli_mode {
    RT_CLI_RENDER,  /* raytrace-cli [options] [SCENE] */
    RT_CLI_COMPARE, /* raytrace-cli compare [--linear|--srgb] [--max-input BYTES] A B */
    RT_CLI_STITCH,  /* raytrace-cli stitch -o OUT [--max-input BYTES] TILE... */
    RT_CLI_HELP,    /* -h, --help */
    RT_CLI_VERSION  /* --version */
} rt_cli_mode;

typedef enum rt_cli_format {
    RT_CLI_FORMAT_PPM,
    RT_CLI_FORMAT_PFM,
    RT_CLI_FORMAT_PNG,  /* 8 bits a channel, the encoding's codes */
    RT_CLI_FORMAT_PNG16 /* 16 bits a channel, linear (--bit-depth 16) */
} rt_cli_format;

/* A setting the user did not give is -1 (the scene's value applies). */
typedef struct rt_cli_options {
    rt_cli_mode mode;
    const char *scene;  /* NULL: the embedded seed scene */
    const char *output; /* path, "-", or with frames > 1 a pattern;
                           default "out.ppm" */
    int width, height;  /* 1 .. 65536, or -1 */
    int spp;            /* 1 .. 65536, or -1 */
    int have_seed;      /* --seed given */
    unsigned long seed; /* 0 .. 4294967295: the sample sequence */
    int depth;          /* 0 .. 64, or -1 */
    int fresnel;        /* rt_fresnel_mode, or -1 */
    int encoding;       /* rt_encoding, or -1 (compare: -1 means linear) */
    int aa;             /* rt_aa_mode, or -1 */
    int aa_depth;       /* 0 .. RT_MAX_AA_DEPTH, or -1 */
    int have_aa_threshold, have_cutoff;
    double aa_threshold; /* >= 0, finite */
    double cutoff;      /* 0 .. 1 */
    int frames;         /* >= 1; default 1 */
    int first_frame, last_frame; /* --frame-range FIRST-LAST: the frames
                                    rendered, 0 .. frames - 1; default all */
    int have_crop;      /* --crop X,Y,W,H given */
    int crop[4];        /* x, y >= 0, width, height >= 1 (checked against
                           the image size once the scene is loaded) */
    int have_dt;        /* --dt given; otherwise dt = 2 pi / frames */
    double dt;          /* radians, finite */
    rt_cli_format format; /* from --format, else from the output's extension,
                             and --bit-depth */
    int bit_depth;      /* --bit-depth: 8 or 16, or 0 if not given */
    int stats, quiet;
    size_t max_input;   /* --max-input: the most bytes read from a scene file or
                           a compared image; 0: not given (each reader's default) */
    const char *compare[2]; /* the two images of the compare mode */
    char *const *tiles; /* stitch: the tiles, given together on the command
                           line */
    int n_tiles;
} rt_cli_options;

/* Parses argv[1 .. argc-1] into *opts. Returns 0 on success; on a usage
 * error returns -1 and writes a one-line message (no trailing newline) into
 * err, of size n (always NUL-terminated when n > 0). Strings in *opts point
 * into argv. --help and --version stop parsing where they appear. */
int rt_cli_parse_args(int argc, char *const argv[], rt_cli_options *opts, char *err, size_t n);

/* True if the output path is a frame pattern: with --frames N > 1, unless
 * it is "-" (standard output). One frame's path is literal. */
int rt_cli_output_is_pattern(const rt_cli_options *o);

/* Checks an output pattern: plain text, "%%" for a percent sign and at most
 * one integer conversion "%d" with optional flag 0 and a width up to 64
 * ("%d", "%4d", "%04d"). Returns 1 if it holds a conversion, 0 if none,
 * -1 (with a message in err) if it is malformed. */
int rt_cli_pattern_check(const char *pattern, char *err, size_t n);

/* The length of the path for frame number `frame` (>= 0), excluding the NUL,
 * of a pattern that passed rt_cli_pattern_check. */
size_t rt_cli_pattern_length(const char *pattern, int frame);

/* Writes the path for frame number `frame` into buf of size n (which should
 * be at least rt_cli_pattern_length + 1; the result is truncated to fit and
 * always NUL-terminated when n > 0). */
void rt_cli_pattern_format(const char *pattern, int frame, char *buf, size_t n);

/* The text of --help, in parts 0 and 1 (printed one after the other);
 * NULL for any other part. */
const char *rt_cli_help_text(int part);

#endif
