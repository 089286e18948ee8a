/* What the CLI needs of its operating system, in one place, with a POSIX
 * and a Windows side (platform.c): stopping on a signal, a monotonic clock,
 * telling whether a stream is a terminal, and the identity of a file.
 *
 * Signals. POSIX: SIGINT, SIGTERM and SIGHUP; Windows: SIGINT (Ctrl-C),
 * SIGBREAK (Ctrl-Break) and SIGTERM. They only set a flag, which the
 * library polls through rt_cli_cancel every few milliseconds of work
 * (reading and committing the scene, rendering), and which the writer
 * checks before renaming (discarding the temporary). The caller then cleans
 * up and calls rt_cli_signal_die, which re-raises the signal with its
 * default action so the parent sees "killed by SIGINT" (POSIX shell status
 * 130; SIGTERM 143, SIGHUP 129). A second signal while the first is being
 * handled removes the temporary file being written (rt_cli_signal_temp) and
 * kills the process at once. A SIGHUP that the parent left ignored (nohup)
 * stays ignored. POSIX handlers do not restart interrupted calls, so a call
 * that waits (opening a FIFO nobody reads, reading a silent pipe) stops.
 * On Windows the handler runs in a thread of its own: it cancels a read or
 * write the main thread waits in, and if the main thread has not ended
 * within half a second, removes the temporary and ends the process itself.
 * The default action of a signal there exits with status 3. */
#ifndef RT_CLI_PLATFORM_H
#define RT_CLI_PLATFORM_H

#include <stdbool.h>

/* Windows: puts standard input, output and error in binary mode, so an
 * image written to stdout or a scene read from stdin is not changed by
 * the C runtime's text mode (LF to CR LF, Ctrl-Z as the end), and the CLI
 * prints the same bytes as on every other system (lines end in LF).
 * POSIX: nothing to do. */
void rt_cli_binary_stdio(void);

/* Windows: replaces *argv by the command line's arguments in UTF-8 (the C
 * runtime's argv is in the ANSI code page, which cannot hold every file
 * name), in one block that lives as long as the process; false, with
 * *argc and *argv untouched, if that fails. POSIX: true, nothing done (the
 * arguments are the bytes given). */
bool rt_cli_utf8_args(int *argc, char ***argv);

/* Installs the handlers (SIGINT and SIGTERM even where the parent left them
 * ignored, as a shell does for background jobs). */
void rt_cli_signals_install(void);

/* An rt_cancel_fn: non-zero once a signal has arrived (ud unused). */
int rt_cli_cancel(void *ud);

/* The number of the first signal received, or 0. */
int rt_cli_signal_pending(void);

/* "SIGINT", "SIGTERM", "SIGHUP", "SIGBREAK" or "a signal". */
const char *rt_cli_signal_name(int sig);

/* Re-raises the pending signal with its default action; returns (with the
 * shell-style status 128 + signal) only if that did not end the process. */
int rt_cli_signal_die(void);

/* The temporary file being written (NULL: none), for the second signal. */
void rt_cli_signal_temp(const char *path);

/* Seconds on a monotonic clock (0 if there is none). */
double rt_cli_now(void);

/* True if file descriptor fd (2: standard error) is a terminal. */
bool rt_cli_is_terminal(int fd);

/* True if path (UTF-8) names a directory. */
bool rt_cli_is_directory(const char *path);

/* A file's identity: two paths name one file when their ids are equal
 * (POSIX: device and inode; Windows: volume serial number and file
 * index). */
typedef struct rt_cli_file_id {
    unsigned long long volume, index;
} rt_cli_file_id;

/* The identity of the file path names, symlinks followed; false if it
 * cannot be had (no such file). */
bool rt_cli_file_identify(const char *path, rt_cli_file_id *id);

#endif
