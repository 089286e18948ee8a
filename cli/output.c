/* Frames through the library's rt_output, and standard output (see output.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "escape.h"
#include "output.h"
#include "platform.h"

/* "PATH: why (strerror)" for a path the library refused. */
static void output_error(const char *path, const rt_output *o, rt_status st, char *err, size_t n)
{
    const char *why = o->why ? o->why : rt_status_string(st);
    char shown[RT_CLI_PATH_SHOWN];
    rt_cli_escape(path, shown, sizeof shown);
    if (o->sys_errno)
        snprintf(err, n, "%s: %s (%s)", shown, why, strerror(o->sys_errno));
    else
        snprintf(err, n, "%s: %s", shown, why);
}

int rt_cli_output_check(const char *path, const rt_cli_file_id *scene, char *err, size_t n)
{
    rt_output o;
    rt_cli_file_id id;
    rt_status rs;
    if (strcmp(path, "-") == 0)
        return 0;
    if (strlen(path) > RT_CLI_PATH_MAX) {
        snprintf(err, n, "output path longer than %d bytes", RT_CLI_PATH_MAX);
        return -1;
    }
    if ((rs = rt_output_check(path, &o)) != RT_OK) {
        output_error(path, &o, rs, err, n);
        return -1;
    }
    if (scene && o.exists && rt_cli_file_identify(o.target, &id) && id.volume == scene->volume &&
        id.index == scene->index) {
        char shown[RT_CLI_PATH_SHOWN];
        snprintf(err, n, "refusing to write over the scene file: '%s' is the scene being read",
                 rt_cli_escape(path, shown, sizeof shown));
        return -1;
    }
    return 0;
}

static rt_status write_image(const rt_image *img, FILE *f, rt_cli_format fmt, rt_encoding enc)
{
    switch (fmt) {
    case RT_CLI_FORMAT_PFM: return rt_image_write_pfm_stream(img, f);
    case RT_CLI_FORMAT_PNG: return rt_image_write_png_stream(img, f, enc, RT_PNG_8BIT);
    case RT_CLI_FORMAT_PNG16: return rt_image_write_png_stream(img, f, RT_ENCODING_LINEAR, RT_PNG_16BIT);
    default: return rt_image_write_ppm_stream(img, f, enc);
    }
}

/* "-": the image goes to standard output, after any frames before it. */
static rt_cli_write_result write_stdout(const rt_image *img, rt_cli_format fmt, rt_encoding enc,
                                               char *err, size_t n)
{
    if (write_image(img, stdout, fmt, enc) != RT_OK || fflush(stdout) != 0 || ferror(stdout)) {
        if (rt_cli_signal_pending() != 0)
            return RT_CLI_WRITE_INTERRUPTED;
        snprintf(err, n, "writing to standard output: %s", strerror(errno));
        return RT_CLI_WRITE_FAILED;
    }
    return RT_CLI_WRITE_OK;
}

rt_cli_write_result rt_cli_output_write(const rt_image *img, const char *path, rt_cli_format fmt,
                                        rt_encoding enc, char *err, size_t n)
{
    rt_output o;
    rt_status st;
    if (strcmp(path, "-") == 0)
        return write_stdout(img, fmt, enc, err, n);
    rt_cli_signal_temp(NULL);
    /* an open interrupted by no signal of ours (an emulator's, one ignored)
     * is tried again; one interrupted by ours stops */
    while ((st = rt_output_open(&o, path)) != RT_OK && o.sys_errno == EINTR && rt_cli_signal_pending() == 0)
        ;
    if (st != RT_OK) {
        if (rt_cli_signal_pending() != 0)
            return RT_CLI_WRITE_INTERRUPTED;
        output_error(path, &o, st, err, n);
        return RT_CLI_WRITE_FAILED;
    }
    rt_cli_signal_temp(o.temp);
    st = write_image(img, o.file, fmt, enc);
    if (st != RT_OK || rt_cli_signal_pending() != 0) {
        int saved = errno;
        rt_output_discard(&o);
        rt_cli_signal_temp(NULL);
        if (rt_cli_signal_pending() != 0)
            return RT_CLI_WRITE_INTERRUPTED;
        char shown[RT_CLI_PATH_SHOWN];
        snprintf(err, n, "%s: cannot be written (%s)", rt_cli_escape(path, shown, sizeof shown), strerror(saved));
        return RT_CLI_WRITE_FAILED;
    }
    st = rt_output_commit(&o);
    rt_cli_signal_temp(NULL);
    if (st != RT_OK && rt_cli_signal_pending() != 0)
        return RT_CLI_WRITE_INTERRUPTED;
    if (st != RT_OK) {
        output_error(path, &o, st, err, n);
        return RT_CLI_WRITE_FAILED;
    }
    return RT_CLI_WRITE_OK;
}
