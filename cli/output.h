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
 * A signal (platform.h) stops a write: the temporary is discarded. */
#ifndef RT_CLI_OUTPUT_H
#define RT_CLI_OUTPUT_H

#include <stddef.h>
#include "options.h"
#include "platform.h"
#include "raytrace.h"

/* Longest output path accepted (a usage error beyond). */
#define RT_CLI_PATH_MAX 4000

/* Checks, before anything is rendered, that path ("-": standard output) can
 * be written (rt_output_check) and is not the file `scene` (compared by
 * identity after following symlinks; scene may be NULL). Returns 0, or -1
 * with a message in err. */
int rt_cli_output_check(const char *path, const rt_cli_file_id *scene, char *err, size_t n);

typedef enum rt_cli_write_result {
    RT_CLI_WRITE_OK,
    RT_CLI_WRITE_FAILED,     /* an I/O error; message in err; nothing left behind */
    RT_CLI_WRITE_INTERRUPTED /* a signal arrived; the temporary was removed */
} rt_cli_write_result;

/* Writes img to path ("-": standard output) through rt_output. */
rt_cli_write_result rt_cli_output_write(const rt_image *img, const char *path, rt_cli_format fmt,
                                        rt_encoding enc, char *err, size_t n);

#endif
