/* Frames through the library's rt_output, standard output, and the signal flag (see output.h). */
#define _POSIX_C_SOURCE 200809L
#define _FILE_OFFSET_BITS 64 /* 32-bit hosts: stat files with 64-bit inodes */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#include "escape.h"
#include "output.h"

static volatile sig_atomic_t caught;
/* The temporary file being written, for the second-signal handler, which may
 * only call async-signal-safe functions (unlink) on a ready-made path. */
static char tmp_path[RT_OUTPUT_PATH_MAX + 1];
static volatile sig_atomic_t tmp_active;

static void on_signal(int sig)
{
    if (caught != 0) {
        if (tmp_active)
            (void)unlink(tmp_path);
        (void)signal(sig, SIG_DFL);
        (void)raise(sig);
        return;
    }
    caught = sig;
}

void rt_cli_signals_install(void)
{
    static const int sigs[] = { SIGINT, SIGTERM, SIGHUP };
    struct sigaction sa;
    size_t i;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaddset(&sa.sa_mask, sigs[i]);
    /* no SA_RESTART: a call that waits (opening a FIFO nobody reads, writing
     * to a full pipe) returns EINTR on a signal, so the signal stops it */
    sa.sa_flags = 0;
    for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        /* nohup's ignored SIGHUP stays ignored: the render outlives the
         * terminal, as asked */
        if (sigs[i] == SIGHUP && sigaction(SIGHUP, NULL, &old) == 0 && old.sa_handler == SIG_IGN)
            continue;
        (void)sigaction(sigs[i], &sa, NULL);
    }
}

int rt_cli_signal_pending(void)
{
    return (int)caught;
}

int rt_cli_cancel(void *ud)
{
    (void)ud;
    return caught != 0;
}

const char *rt_cli_signal_name(int sig)
{
    switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    }
    return "a signal";
}

int rt_cli_signal_die(void)
{
    int sig = (int)caught;
    if (sig == 0)
        return 1;
    fflush(NULL);
    (void)signal(sig, SIG_DFL);
    (void)raise(sig);
    return 128 + sig;
}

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

int rt_cli_output_check(const char *path, const struct stat *scene, char *err, size_t n)
{
    rt_output o;
    struct stat st;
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
    if (scene && o.exists && stat(o.target, &st) == 0 && st.st_dev == scene->st_dev &&
        st.st_ino == scene->st_ino) {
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
        if (caught != 0)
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
    tmp_active = 0;
    /* an open interrupted by no signal of ours (an emulator's, one ignored)
     * is tried again; one interrupted by ours stops */
    while ((st = rt_output_open(&o, path)) != RT_OK && o.sys_errno == EINTR && caught == 0)
        ;
    if (st != RT_OK) {
        if (caught != 0)
            return RT_CLI_WRITE_INTERRUPTED;
        output_error(path, &o, st, err, n);
        return RT_CLI_WRITE_FAILED;
    }
    memcpy(tmp_path, o.temp, sizeof o.temp);
    tmp_active = o.temp[0] != '\0';
    st = write_image(img, o.file, fmt, enc);
    if (st != RT_OK || caught != 0) {
        int saved = errno;
        rt_output_discard(&o);
        tmp_active = 0;
        if (caught != 0)
            return RT_CLI_WRITE_INTERRUPTED;
        char shown[RT_CLI_PATH_SHOWN];
        snprintf(err, n, "%s: cannot be written (%s)", rt_cli_escape(path, shown, sizeof shown), strerror(saved));
        return RT_CLI_WRITE_FAILED;
    }
    st = rt_output_commit(&o);
    tmp_active = 0;
    if (st != RT_OK && caught != 0)
        return RT_CLI_WRITE_INTERRUPTED;
    if (st != RT_OK) {
        output_error(path, &o, st, err, n);
        return RT_CLI_WRITE_FAILED;
    }
    return RT_CLI_WRITE_OK;
}
