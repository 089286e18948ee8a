/* Writing frames safely, and stopping cleanly on a signal.
 *
 * A frame goes to a temporary file beside its target, ".NAME.tmp.XXXXXX"
 * (mkstemp), which is flushed, synced, closed and only then renamed over the
 * target: an interrupted or failed run never leaves a truncated image under
 * the output name.
 *
 * SIGINT, SIGTERM and SIGHUP only set a flag, which the render's progress
 * callback polls after every row (cancelling the render) and which the writer
 * checks before renaming (discarding the temporary). The caller then cleans up
 * and calls rt_cli_signal_die, which re-raises the signal with its default
 * action so the parent sees "killed by SIGINT" (shell status 130; SIGTERM 143,
 * SIGHUP 129). A second signal while the first is being handled removes a
 * temporary file that is being written and kills the process at once. */
#ifndef RT_CLI_OUTPUT_H
#define RT_CLI_OUTPUT_H

#include <stddef.h>
#include <sys/stat.h>
#include "raytrace.h"
#include "options.h"

/* Longest output path accepted (a usage error beyond). */
#define RT_CLI_PATH_MAX 4000

/* Installs the handlers for SIGINT, SIGTERM and SIGHUP (even where the
 * parent left them ignored, as a shell does for background jobs). */
void rt_cli_signals_install(void);

/* The number of the first signal received, or 0. */
int rt_cli_signal_pending(void);

/* "SIGINT", "SIGTERM", "SIGHUP" or "a signal". */
const char *rt_cli_signal_name(int sig);

/* Re-raises the pending signal with its default action; returns (with the
 * shell-style status 128 + signal) only if that did not end the process. */
int rt_cli_signal_die(void);

/* Checks, before anything is rendered, that path can be written: its
 * directory exists and is writable, it is not a directory, and it is not the
 * file `scene` (compared by device and inode; scene may be NULL). Returns 0,
 * or -1 with a message in err. */
int rt_cli_output_check(const char *path, const struct stat *scene, char *err, size_t n);

typedef enum rt_cli_write_result {
    RT_CLI_WRITE_OK,
    RT_CLI_WRITE_FAILED,     /* an I/O error; message in err; nothing left behind */
    RT_CLI_WRITE_INTERRUPTED /* a signal arrived; the temporary was removed */
} rt_cli_write_result;

/* Writes img to path through a temporary file and rename. */
rt_cli_write_result rt_cli_output_write(const rt_image *img, const char *path, rt_cli_format fmt,
                                        rt_encoding enc, char *err, size_t n);

#endif
