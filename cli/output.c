/* Temporary file + rename for each frame, and the signal flag (see output.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#include "output.h"

static volatile sig_atomic_t rt_cli_signal;
/* The temporary file being written, for the second-signal handler, which may
 * only call async-signal-safe functions (unlink) on a ready-made path. */
static char rt_cli_tmp_path[RT_CLI_PATH_MAX + 64];
static volatile sig_atomic_t rt_cli_tmp_active;

static void rt_cli_on_signal(int sig)
{
    if (rt_cli_signal != 0) {
        if (rt_cli_tmp_active)
            (void)unlink(rt_cli_tmp_path);
        (void)signal(sig, SIG_DFL);
        (void)raise(sig);
        return;
    }
    rt_cli_signal = sig;
}

void rt_cli_signals_install(void)
{
    static const int sigs[] = { SIGINT, SIGTERM, SIGHUP };
    struct sigaction sa;
    size_t i;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = rt_cli_on_signal;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaddset(&sa.sa_mask, sigs[i]);
    /* nothing waits on a slow device, so restarting calls loses nothing; the
     * flag is polled after every row and before every rename */
    sa.sa_flags = SA_RESTART;
    for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        (void)sigaction(sigs[i], &sa, NULL);
}

int rt_cli_signal_pending(void)
{
    return (int)rt_cli_signal;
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
    int sig = (int)rt_cli_signal;
    if (sig == 0)
        return 1;
    fflush(NULL);
    (void)signal(sig, SIG_DFL);
    (void)raise(sig);
    return 128 + sig;
}

/* Length of the directory part of path, including its final '/' (0: none). */
static size_t rt_cli_dir_length(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? (size_t)(slash - path) + 1 : 0;
}

int rt_cli_output_check(const char *path, const struct stat *scene, char *err, size_t n)
{
    char dir[RT_CLI_PATH_MAX + 2];
    size_t len = strlen(path), dlen = rt_cli_dir_length(path);
    struct stat st;
    if (len > RT_CLI_PATH_MAX) {
        snprintf(err, n, "output path longer than %d bytes", RT_CLI_PATH_MAX);
        return -1;
    }
    if (dlen == len) {
        snprintf(err, n, "output '%s' names a directory, not a file", path);
        return -1;
    }
    if (dlen == 0) {
        strcpy(dir, ".");
    } else {
        /* keep the '/' of "/name" so the root stays the root */
        memcpy(dir, path, dlen);
        dir[dlen > 1 ? dlen - 1 : dlen] = '\0';
    }
    if (stat(dir, &st) != 0) {
        if (errno == ENOENT)
            snprintf(err, n, "%s: output directory '%s' does not exist", path, dir);
        else
            snprintf(err, n, "%s: output directory '%s': %s", path, dir, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        snprintf(err, n, "%s: '%s' is not a directory", path, dir);
        return -1;
    }
    if (access(dir, W_OK | X_OK) != 0) {
        snprintf(err, n, "%s: cannot write in directory '%s': %s", path, dir, strerror(errno));
        return -1;
    }
    if (stat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode)) {
            snprintf(err, n, "output '%s' is a directory", path);
            return -1;
        }
        if (scene && st.st_dev == scene->st_dev && st.st_ino == scene->st_ino) {
            snprintf(err, n, "refusing to write over the scene file: '%s' is the scene being read",
                     path);
            return -1;
        }
    }
    return 0;
}

/* Builds "<dir>/.<name>.tmp.XXXXXX" for path; long names are shortened so the
 * temporary's name stays within the usual 255-byte limit. */
static void rt_cli_tmp_name(const char *path, char *buf, size_t n)
{
    size_t dlen = rt_cli_dir_length(path);
    const char *base = path + dlen;
    int blen = (int)(strlen(base) > 200 ? 200 : strlen(base));
    snprintf(buf, n, "%.*s.%.*s.tmp.XXXXXX", (int)dlen, path, blen, base);
}

static rt_cli_write_result rt_cli_write_failed(const char *what, const char *path, char *err,
                                               size_t n)
{
    snprintf(err, n, "%s: %s: %s", path, what, strerror(errno));
    return RT_CLI_WRITE_FAILED;
}

/* Writes the image into the open temporary file and closes it. */
static rt_cli_write_result rt_cli_write_stream(int fd, const rt_image *img, const char *path,
                                               rt_cli_format fmt, rt_encoding enc, char *err,
                                               size_t n)
{
    FILE *f = fdopen(fd, "wb");
    rt_status st;
    int saved;
    if (!f) {
        saved = errno;
        close(fd);
        errno = saved;
        return rt_cli_write_failed("cannot open temporary file", path, err, n);
    }
    st = fmt == RT_CLI_FORMAT_PFM ? rt_image_write_pfm_stream(img, f)
                                  : rt_image_write_ppm_stream(img, f, enc);
    if (st != RT_OK || fflush(f) != 0) {
        saved = errno;
        fclose(f);
        errno = saved;
        return rt_cli_write_failed("write failed", path, err, n);
    }
    /* fsync is refused (EINVAL) by some special files; that is no failure */
    if (fsync(fileno(f)) != 0 && errno != EINVAL) {
        saved = errno;
        fclose(f);
        errno = saved;
        return rt_cli_write_failed("write failed", path, err, n);
    }
    if (fclose(f) != 0)
        return rt_cli_write_failed("write failed", path, err, n);
    return RT_CLI_WRITE_OK;
}

rt_cli_write_result rt_cli_output_write(const rt_image *img, const char *path, rt_cli_format fmt,
                                        rt_encoding enc, char *err, size_t n)
{
    rt_cli_write_result r;
    mode_t mask;
    int fd;
    rt_cli_tmp_active = 0;
    rt_cli_tmp_name(path, rt_cli_tmp_path, sizeof rt_cli_tmp_path);
    fd = mkstemp(rt_cli_tmp_path);
    if (fd < 0)
        return rt_cli_write_failed("cannot create a temporary file", path, err, n);
    rt_cli_tmp_active = 1;
    /* mkstemp makes the file private (0600); give the image the mode a plain
     * fopen would. Best effort: if it fails the image is merely private. */
    mask = umask(0);
    umask(mask);
    (void)fchmod(fd, (mode_t)(0666 & ~mask));
    r = rt_cli_write_stream(fd, img, path, fmt, enc, err, n);
    if (r == RT_CLI_WRITE_OK && rt_cli_signal != 0)
        r = RT_CLI_WRITE_INTERRUPTED;
    if (r == RT_CLI_WRITE_OK && rename(rt_cli_tmp_path, path) != 0)
        r = rt_cli_write_failed("cannot rename the temporary file into place", path, err, n);
    if (r != RT_CLI_WRITE_OK)
        (void)unlink(rt_cli_tmp_path);
    rt_cli_tmp_active = 0;
    return r;
}
