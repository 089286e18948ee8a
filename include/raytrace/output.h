/* rt_output: writing a file so that nothing of the user's is ever lost.
 *
 * An output path names one of:
 *   - a regular file, or nothing yet: the data goes to a new, uniquely named
 *     temporary beside the final file (".NAME.tmp.XXXXXX", created
 *     exclusively, so it never follows a symlink or touches an existing
 *     file), which is flushed, synced, closed and only then renamed over the
 *     target. The old file stays whole until the rename, and readers see the
 *     old file or the new one, never a mixture. Two writers of one path both
 *     succeed, and the last rename wins. An existing file keeps its
 *     permission bits (and, where allowed, its owner).
 *   - a symlink: it is followed to its final target, which is replaced as
 *     above; the link stays a link.
 *   - a FIFO, a character device or a terminal: opened and written directly,
 *     never replaced or removed.
 * Refused before anything is created, so a caller can check every output
 * before starting work (rt_output_check): a directory, a block device or
 * socket, a file the caller may not write (a file with no write bit is
 * refused even for root), a name too long for its directory, a directory
 * that does not exist or cannot be written, and a file that cannot be
 * replaced (another user's file in a sticky directory such as /tmp).
 *
 * Nothing is removed that this module did not create: a failed or abandoned
 * write removes its own temporary file and leaves the target as it was.
 *
 * Where POSIX is available (unistd.h: Linux, the BSDs, macOS, Cygwin) all of
 * the above holds. On Windows paths are UTF-8 (given to the wide-character
 * calls), and '\\' and a drive's "C:" end a directory as '/' does; the
 * temporary is created exclusively (CREATE_NEW), flushed to the disk and
 * moved over the target in one step (MoveFileExW, MOVEFILE_REPLACE_EXISTING
 * | MOVEFILE_WRITE_THROUGH), retried for up to a second while another
 * process holds the target open; a device or pipe (NUL, CON,
 * \\.\pipe\NAME) is written in place; a directory, a read-only file, a
 * directory part that is missing or not a directory, and a name longer than
 * 255 UTF-16 units are refused first. Windows has no permission bits or
 * owners to keep, and a symbolic link there is replaced itself, not followed.
 * Elsewhere (plain C99) the temporary is made by probing names with fopen,
 * which cannot be exclusive, symlinks are not recognised and an existing
 * target is replaced only where rename() allows it (never by removing it
 * first); special files are not recognised either. */
#ifndef RAYTRACE_OUTPUT_H
#define RAYTRACE_OUTPUT_H

#include <stdbool.h>
#include <stdio.h>
#include "api.h"
#include "status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The longest path (target or temporary, NUL excluded) handled. */
#define RT_OUTPUT_PATH_MAX 4095

typedef enum rt_output_kind {
    RT_OUTPUT_FILE,  /* a regular file (or a new one): temporary + rename */
    RT_OUTPUT_STREAM /* a FIFO, character device or terminal (Windows: a
                        device or pipe): written in place */
} rt_output_kind;

/* An output being checked or written. Zero it (or let rt_output_check or
 * rt_output_open fill it); it owns no memory, only, while open, a FILE and a
 * temporary file. */
typedef struct rt_output {
    rt_output_kind kind;
    bool exists;      /* the target existed when checked */
    FILE *file;       /* while open: where the data goes */
    const char *why;  /* after a failure: what went wrong, a static English
                         phrase such as "is write-protected" (NULL if none) */
    int sys_errno;    /* after a failure: the errno that explains it, or 0 */
    unsigned mode;    /* permission bits the file is given */
    long uid, gid;    /* owner to restore (-1: leave as created) */
    char target[RT_OUTPUT_PATH_MAX + 1]; /* the file finally written: the path
                                            with its symlinks followed */
    char temp[RT_OUTPUT_PATH_MAX + 1];   /* the temporary while open, else "" */
} rt_output;

/* Checks, without creating or changing anything, that path can be written
 * as described above, and fills *out (kind, exists, target). RT_ERR_IO with
 * out->why and out->sys_errno if not; RT_ERR_TOO_LARGE for a path longer
 * than RT_OUTPUT_PATH_MAX; RT_ERR_INVALID_ARGUMENT for an empty path. */
RT_API rt_status rt_output_check(const char *path, rt_output *out);

/* Checks path as rt_output_check does and opens it for writing: out->file
 * receives the data (binary). Finish with rt_output_commit or
 * rt_output_discard. */
RT_API rt_status rt_output_open(rt_output *out, const char *path);

/* Flushes, syncs and closes out->file and renames the temporary over the
 * target. On failure the temporary is removed and the target is as it was.
 * Either way the output is closed. */
RT_API rt_status rt_output_commit(rt_output *out);

/* Closes out->file and removes the temporary; the target is untouched.
 * Safe on an output that is not open. */
RT_API void rt_output_discard(rt_output *out);

#ifdef __cplusplus
}
#endif

#endif
