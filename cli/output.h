/* Writing frames safely, and stopping cleanly on a signal.
 *
 * A frame goes through the library's rt_output (raytrace/output.h): a
 * regular file (or a new path) is written to a temporary ".NAME.tmp.XXXXXX"
 * beside it, created exclusively, flushed, synced and renamed over the target
 * once complete; a symlink is followed and its file replaced; a FIFO, a
 * character device or a terminal is written directly; "-" is standard output
 * (several frames: one image after another). An interrupted or failed run
 * never leaves a truncated image under the output name or harms a file.
 *
 * SIGINT, SIGTERM and SIGHUP only set a flag, which the library polls through
 * rt_cli_cancel every few milliseconds of work (reading and committing the
 * scene, rendering), and which the writer checks before renaming (discarding
 * the temporary). The caller then cleans up and calls rt_cli_signal_die,
 * which re-raises the signal with its default action so the parent sees
 * "killed by SIGINT" (shell status 130; SIGTERM 143, SIGHUP 129). A second
 * signal while the first is being handled removes a temporary file that is
 * being written and kills the process at once. A SIGHUP that the parent left
 * ignored (nohup) stays ignored. */
#ifndef RT_CLI_OUTPUT_H
#define RT_CLI_OUTPUT_H

#include <stddef.h>
#include <sys/stat.h>
#include "raytrace.h"
#include "options.h"

/* Longest output path accepted (a usage error beyond). */
#define RT_CLI_PATH_MAX 4000

/* Installs the handlers for SIGINT, SIGTERM and SIGHUP (the first two even
 * where the parent left them ignored, as a shell does for background jobs;
 * an ignored SIGHUP stays ignored). */
void rt_cli_signals_install(void);

/* An rt_cancel_fn: non-zero once a signal has arrived (ud unused). */
int rt_cli_cancel(void *ud);

/* The number of the first signal received, or 0. */
int rt_cli_signal_pending(void);

/* "SIGINT", "SIGTERM", "SIGHUP" or "a signal". */
const char *rt_cli_signal_name(int sig);

/* Re-raises the pending signal with its default action; returns (with the
 * shell-style status 128 + signal) only if that did not end the process. */
int rt_cli_signal_die(void);

/* Checks, before anything is rendered, that path ("-": standard output) can
 * be written (rt_output_check) and is not the file `scene` (compared by
 * device and inode after following symlinks; scene may be NULL). Returns 0,
 * or -1 with a message in err. */
int rt_cli_output_check(const char *path, const struct stat *scene, char *err, size_t n);

typedef enum rt_cli_write_result {
    RT_CLI_WRITE_OK,
    RT_CLI_WRITE_FAILED,     /* an I/O error; message in err; nothing left behind */
    RT_CLI_WRITE_INTERRUPTED /* a signal arrived; the temporary was removed */
} rt_cli_write_result;

/* Writes img to path ("-": standard output) through rt_output. */
rt_cli_write_result rt_cli_output_write(const rt_image *img, const char *path, rt_cli_format fmt,
                                        rt_encoding enc, char *err, size_t n);

#endif
