/* The CLI's operating-system layer (see platform.h): the POSIX side, and
 * the Windows side (mingw-w64, MSVC), chosen by _WIN32. */
#ifndef _WIN32
#define _POSIX_C_SOURCE 200809L
#define _FILE_OFFSET_BITS 64 /* 32-bit hosts: stat files with 64-bit inodes */
#endif
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "platform.h"
#include "raytrace/output.h"
#ifdef _WIN32
#include <fcntl.h>
#include <io.h>
#include <windows.h>
#include <shellapi.h> /* CommandLineToArgvW */
#else
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#endif

static volatile sig_atomic_t caught;
/* The temporary file being written, for the second-signal handler, which may
 * only call async-signal-safe functions (unlink) on a ready-made path. */
static char tmp_path[RT_OUTPUT_PATH_MAX + 1];
static volatile sig_atomic_t tmp_active;

#ifdef _WIN32
/* The main thread, and how long the handler's thread waits for it to end. */
static HANDLE main_thread;
#define STOP_WAIT_MS 500
/* What the C runtime's default action for a signal exits with. */
#define WINDOWS_SIGNAL_STATUS 3
static const int sigs[] = { SIGINT, SIGBREAK, SIGTERM };
#else
static const int sigs[] = { SIGINT, SIGTERM, SIGHUP };
#endif

static void temp_remove(void)
{
    if (!tmp_active)
        return;
#ifdef _WIN32
    (void)remove(tmp_path);
#else
    (void)unlink(tmp_path);
#endif
}

static void on_signal(int sig)
{
    if (caught != 0) {
        temp_remove();
        (void)signal(sig, SIG_DFL);
        (void)raise(sig);
        return;
    }
#ifdef _WIN32
    /* a handler set by signal() is reset to the default before it runs */
    (void)signal(sig, on_signal);
#endif
    caught = sig;
#ifdef _WIN32
    /* Ctrl-C is handled in a thread of its own, while the main thread may
     * wait in a read or write (a silent pipe): that is cancelled; if the
     * main thread has still not ended after STOP_WAIT_MS, this one ends
     * the process, removing the temporary being written. TerminateProcess
     * hands the status over in one step, where _exit first shuts the
     * process down from this thread (under Wine that once ended with
     * status 0). */
    if (main_thread) {
        (void)CancelSynchronousIo(main_thread);
        if (WaitForSingleObject(main_thread, STOP_WAIT_MS) == WAIT_TIMEOUT) {
            temp_remove();
            (void)TerminateProcess(GetCurrentProcess(), WINDOWS_SIGNAL_STATUS);
        }
    }
#endif
}

void rt_cli_signal_temp(const char *path)
{
    tmp_active = 0;
    if (path && path[0] && strlen(path) < sizeof tmp_path) {
        memcpy(tmp_path, path, strlen(path) + 1);
        tmp_active = 1;
    }
}

#ifdef _WIN32

void rt_cli_binary_stdio(void)
{
    (void)_setmode(_fileno(stdin), _O_BINARY);
    (void)_setmode(_fileno(stdout), _O_BINARY);
    (void)_setmode(_fileno(stderr), _O_BINARY);
}

bool rt_cli_utf8_args(int *argc, char ***argv)
{
    int n, i;
    size_t bytes = 0, at, end;
    wchar_t **w = CommandLineToArgvW(GetCommandLineW(), &n);
    char **args = NULL;
    if (!w)
        return false;
    for (i = 0; i < n; i++) {
        int len = WideCharToMultiByte(CP_UTF8, 0, w[i], -1, NULL, 0, NULL, NULL);
        if (len <= 0)
            break;
        bytes += (size_t)len;
    }
    /* the pointers (and argv[argc] = NULL), then the strings */
    if (i == n)
        args = malloc(((size_t)n + 1) * sizeof *args + bytes);
    if (!args) {
        LocalFree(w);
        return false;
    }
    at = ((size_t)n + 1) * sizeof *args;
    end = at + bytes;
    for (i = 0; i < n; i++) {
        args[i] = (char *)args + at;
        at += (size_t)WideCharToMultiByte(CP_UTF8, 0, w[i], -1, args[i], (int)(end - at), NULL, NULL);
    }
    args[n] = NULL;
    LocalFree(w);
    *argc = n;
    *argv = args;
    return true;
}

void rt_cli_signals_install(void)
{
    size_t i;
    if (!DuplicateHandle(GetCurrentProcess(), GetCurrentThread(), GetCurrentProcess(), &main_thread, 0, FALSE,
                         DUPLICATE_SAME_ACCESS))
        main_thread = NULL;
    for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        (void)signal(sigs[i], on_signal);
}

bool rt_cli_is_terminal(int fd)
{
    return _isatty(fd) != 0;
}

double rt_cli_now(void)
{
    LARGE_INTEGER t, f;
    if (!QueryPerformanceCounter(&t) || !QueryPerformanceFrequency(&f) || f.QuadPart == 0)
        return 0;
    return (double)t.QuadPart / (double)f.QuadPart;
}

/* path (UTF-8) as UTF-16 in w (RT_OUTPUT_PATH_MAX + 1 units); false if it
 * is not UTF-8 or too long. */
static bool wide(const char *path, wchar_t *w)
{
    return MultiByteToWideChar(CP_UTF8, MB_ERR_INVALID_CHARS, path, -1, w, RT_OUTPUT_PATH_MAX + 1) > 0;
}

bool rt_cli_is_directory(const char *path)
{
    wchar_t w[RT_OUTPUT_PATH_MAX + 1];
    DWORD a;
    if (!wide(path, w))
        return false;
    a = GetFileAttributesW(w);
    return a != INVALID_FILE_ATTRIBUTES && (a & FILE_ATTRIBUTE_DIRECTORY);
}

bool rt_cli_file_identify(const char *path, rt_cli_file_id *id)
{
    wchar_t w[RT_OUTPUT_PATH_MAX + 1];
    BY_HANDLE_FILE_INFORMATION info;
    HANDLE h;
    bool ok;
    if (!wide(path, w))
        return false;
    /* no access asked, every sharing allowed: only the file's identity */
    h = CreateFileW(w, 0, FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, NULL, OPEN_EXISTING,
                    FILE_FLAG_BACKUP_SEMANTICS, NULL);
    if (h == INVALID_HANDLE_VALUE)
        return false;
    ok = GetFileInformationByHandle(h, &info) != 0;
    CloseHandle(h);
    if (ok) {
        id->volume = info.dwVolumeSerialNumber;
        id->index = (unsigned long long)info.nFileIndexHigh << 32 | info.nFileIndexLow;
    }
    return ok;
}

#else

void rt_cli_binary_stdio(void)
{
}

bool rt_cli_utf8_args(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    return true;
}

void rt_cli_signals_install(void)
{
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

bool rt_cli_is_terminal(int fd)
{
    return isatty(fd) != 0;
}

double rt_cli_now(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
        return 0;
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

bool rt_cli_is_directory(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

bool rt_cli_file_identify(const char *path, rt_cli_file_id *id)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return false;
    id->volume = (unsigned long long)st.st_dev;
    id->index = (unsigned long long)st.st_ino;
    return true;
}

#endif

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
#ifdef _WIN32
    case SIGBREAK: return "SIGBREAK";
#else
    case SIGHUP: return "SIGHUP";
#endif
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
