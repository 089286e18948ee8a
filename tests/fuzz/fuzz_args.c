/* libFuzzer target: the CLI's option parser (rt_cli_parse_args, cli/options.c)
 * on any argument list. The input is split at NUL bytes into argv[1..]:
 * every NUL ends an argument (so "\0\0" gives two empty ones) and bytes after
 * the last NUL form one more. What parses is checked against the promises of
 * cli/options.h: the message is always terminated, an accepted output pattern
 * passes rt_cli_pattern_check, rt_cli_pattern_format writes exactly
 * rt_cli_pattern_length bytes for the first and the last frame, a frame
 * range lies inside the run, a crop holds a pixel, and stitch's tiles lie
 * inside argv. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "options.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Checks the output pattern's helpers on one frame number. */
static void check_pattern(const char *pattern, int frame)
{
    size_t len = rt_cli_pattern_length(pattern, frame), n = len + 1;
    char *buf = malloc(n);
    if (!buf)
        return;
    memset(buf, 'x', n);
    rt_cli_pattern_format(pattern, frame, buf, n);
    if (buf[len] != '\0' || strlen(buf) != len)
        abort();
    if (len > 0) { /* a short buffer truncates and still terminates */
        rt_cli_pattern_format(pattern, frame, buf, len);
        if (buf[len - 1] != '\0')
            abort();
    }
    free(buf);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1), **argv;
    char err[256], perr[256];
    size_t i, argc = 1;
    rt_cli_options opts;
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    for (i = 0; i < size; i++)
        argc += text[i] == '\0';
    if (size > 0 && text[size - 1] == '\0')
        argc--; /* the final NUL ends the last argument */
    argc += size > 0;
    argv = malloc((argc + 1) * sizeof *argv);
    if (!argv) {
        free(text);
        return 0;
    }
    argv[0] = "raytrace-cli";
    {
        size_t k = 1, start = 0;
        for (i = 0; i < size; i++)
            if (text[i] == '\0') {
                argv[k++] = text + start;
                start = i + 1;
            }
        if (start < size)
            argv[k++] = text + start;
        argv[k] = NULL;
        if (k != argc)
            abort();
    }
    memset(err, 'x', sizeof err);
    if (rt_cli_parse_args((int)argc, argv, &opts, err, sizeof err) == 0) {
        if (opts.mode == RT_CLI_RENDER && rt_cli_output_is_pattern(&opts)) {
            if (rt_cli_pattern_check(opts.output, perr, sizeof perr) <= 0)
                abort(); /* the parser accepted a pattern it must refuse */
            check_pattern(opts.output, 0);
            check_pattern(opts.output, opts.frames - 1);
        }
        if (opts.mode == RT_CLI_HELP && (!rt_cli_help_text(0) || !rt_cli_help_text(1) || rt_cli_help_text(2)))
            abort();
        /* a frame range inside the run, a crop of at least a pixel */
        if (opts.mode == RT_CLI_RENDER &&
            (opts.first_frame < 0 || opts.first_frame > opts.last_frame || opts.last_frame >= opts.frames))
            abort();
        if (opts.mode == RT_CLI_RENDER && opts.have_crop &&
            (opts.crop[0] < 0 || opts.crop[1] < 0 || opts.crop[2] < 1 || opts.crop[3] < 1))
            abort();
        /* stitch: one or more tiles, given together, inside argv */
        if (opts.mode == RT_CLI_STITCH &&
            (opts.n_tiles < 1 || opts.tiles < argv + 2 || opts.tiles + opts.n_tiles > argv + argc))
            abort();
    } else if (memchr(err, '\0', sizeof err) == NULL) {
        abort();
    }
    free(argv);
    free(text);
    return 0;
}
