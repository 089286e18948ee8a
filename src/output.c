/* Writing an output file without losing anything (see raytrace/output.h). */
/* RT_OUTPUT_POSIX=0 builds the plain C99 fallback anywhere (CI compiles it). */
#ifndef RT_OUTPUT_POSIX
#if defined(__unix__) || defined(__unix) || (defined(__APPLE__) && defined(__MACH__))
#define RT_OUTPUT_POSIX 1
#else
#define RT_OUTPUT_POSIX 0
#endif
#endif
#if RT_OUTPUT_POSIX
#define _XOPEN_SOURCE 700 /* POSIX.1-2008 with S_ISVTX */
#define _FILE_OFFSET_BITS 64 /* 32-bit hosts: stat files with 64-bit inodes */
#endif

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include "file_internal.h"
#include "hash_internal.h"
#include "raytrace/output.h"

#if RT_OUTPUT_POSIX
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#elif defined(_WIN32)
#include <fcntl.h>
#include <io.h>
#include <windows.h>
#endif

/* Symlinks followed before giving up (Linux's own limit). */
#define MAX_LINK_HOPS 40
/* Unique names tried for the temporary before giving up. */
#define MAX_TEMP_TRIES 100
/* Windows: a name's limit in UTF-16 units, and the retries of a
 * replacement another process holds up (REPLACE_TRIES x REPLACE_WAIT_MS). */
#define WINDOWS_NAME_MAX 255
#define REPLACE_TRIES 50
#define REPLACE_WAIT_MS 20

static rt_status fail(rt_output *o, const char *why, int err)
{
    o->why = why;
    o->sys_errno = err;
    return RT_ERR_IO;
}

/* Length of the directory part of path, its final '/' included (0: none);
 * on Windows '\\' and a drive's "C:" end it too. */
static size_t dir_length(const char *path)
{
    const char *slash = strrchr(path, '/');
#ifdef _WIN32
    const char *back = strrchr(path, '\\');
    if (back && (!slash || back > slash))
        slash = back;
    if (!slash && path[0] && path[1] == ':')
        slash = path + 1;
#endif
    return slash ? (size_t)(slash - path) + 1 : 0;
}

/* Writes the name of temporary number `attempt` for o->target into o->temp:
 * ".NAME.tmp.XXXXXX" beside it, with NAME shortened so the whole name stays
 * within name_max bytes. Six characters of 36 from the process, the clock, the
 * address of o and the attempt keep concurrent writers apart; exclusive
 * creation makes a clash harmless. */
static void temp_name(rt_output *o, uint32_t salt, int attempt, long name_max)
{
    static const char digits[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    size_t dlen = dir_length(o->target), blen = strlen(o->target + dlen), room;
    uint32_t h = rti_hash32(salt ^ rti_hash32((uint32_t)attempt ^ rti_hash32((uint32_t)clock())));
    char suffix[7];
    int i;
    for (i = 0; i < 6; i++) {
        suffix[i] = digits[h % 36];
        h = h / 36 ^ rti_hash32(h + (uint32_t)i);
    }
    suffix[6] = '\0';
    room = name_max > 12 ? (size_t)name_max - 12 : 1; /* "." ".tmp." and six */
    if (blen > room)
        blen = room;
    /* a shortened name ends on a whole UTF-8 character (Windows needs it) */
    while (blen > 0 && blen < strlen(o->target + dlen) && ((unsigned char)o->target[dlen + blen] & 0xC0) == 0x80)
        blen--;
    if (dlen + blen + 12 > RT_OUTPUT_PATH_MAX)
        blen = 0; /* rt_output_check keeps dlen + 12 within the limit */
    sprintf(o->temp, "%.*s.%.*s.tmp.%s", (int)dlen, o->target, (int)blen, o->target + dlen, suffix);
}

static void init(rt_output *o)
{
    memset(o, 0, sizeof *o);
    o->kind = RT_OUTPUT_FILE;
    o->uid = o->gid = -1;
    o->mode = 0666;
}

#if RT_OUTPUT_POSIX

/* Follows symlinks from o->target (the path as given) to the file finally
 * named, leaving its path in o->target and its lstat in *st. */
static rt_status resolve(rt_output *o, struct stat *st)
{
    char link[RT_OUTPUT_PATH_MAX + 1];
    int hops;
    for (hops = 0;; hops++) {
        size_t dlen;
        ssize_t n;
        if (lstat(o->target, st) != 0) {
            if (errno == ENOENT) {
                o->exists = false;
                return RT_OK;
            }
            return fail(o, "cannot be examined", errno);
        }
        if (!S_ISLNK(st->st_mode)) {
            o->exists = true;
            return RT_OK;
        }
        if (hops == MAX_LINK_HOPS)
            return fail(o, "has too many levels of symbolic links", ELOOP);
        n = readlink(o->target, link, sizeof link);
        if (n < 0)
            return fail(o, "is a symbolic link that cannot be read", errno);
        if (n == 0 || (size_t)n >= sizeof link)
            return fail(o, "is a symbolic link too long to follow", ENAMETOOLONG);
        link[n] = '\0';
        /* a relative link is relative to the link's own directory */
        dlen = link[0] == '/' ? 0 : dir_length(o->target);
        if (dlen + (size_t)n > RT_OUTPUT_PATH_MAX)
            return fail(o, "is a symbolic link too long to follow", ENAMETOOLONG);
        memcpy(o->target + dlen, link, (size_t)n + 1);
    }
}

/* The directory of o->target ("." for a bare name, "/" for the root). */
static void target_dir(const rt_output *o, char *dir)
{
    size_t dlen = dir_length(o->target);
    if (dlen == 0) {
        memcpy(dir, ".", 2);
        return;
    }
    memcpy(dir, o->target, dlen);
    dir[dlen > 1 ? dlen - 1 : dlen] = '\0';
}

/* The checks that need the target's directory; *name_max receives its limit
 * on a name's length. */
static rt_status check_dir(rt_output *o, const struct stat *target, long *name_max)
{
    char dir[RT_OUTPUT_PATH_MAX + 1];
    size_t blen = strlen(o->target + dir_length(o->target));
    struct stat st;
    target_dir(o, dir);
    if (blen == 0)
        return fail(o, "names a directory, not a file", EISDIR);
    if (stat(dir, &st) != 0)
        return fail(o, errno == ENOENT ? "is in a directory that does not exist"
                                       : "is in a directory that cannot be examined",
                    errno);
    if (!S_ISDIR(st.st_mode))
        return fail(o, "is in a path whose directory part is not a directory", ENOTDIR);
    if (access(dir, W_OK | X_OK) != 0)
        return fail(o, "is in a directory that cannot be written", errno);
    errno = 0;
    *name_max = pathconf(dir, _PC_NAME_MAX);
    if (*name_max <= 0)
        *name_max = 255; /* no limit reported: the usual one */
    if (blen > (size_t)*name_max)
        return fail(o, "has a name too long for its directory", ENAMETOOLONG);
    if (dir_length(o->target) + 12 > RT_OUTPUT_PATH_MAX)
        return fail(o, "is too long a path to make a temporary beside", ENAMETOOLONG);
    /* in a sticky directory only the owners of a file or of the directory
     * may rename over it */
    if (o->exists && (st.st_mode & S_ISVTX) && geteuid() != 0 && target->st_uid != geteuid() &&
        st.st_uid != geteuid())
        return fail(o, "cannot be replaced: it belongs to another user in a sticky directory", EPERM);
    return RT_OK;
}

/* A FIFO or character device is written where it is, through the path as
 * given: it may be a link only the kernel can follow, such as /dev/stdout. */
static rt_status check_stream(rt_output *o, const char *path)
{
    o->kind = RT_OUTPUT_STREAM;
    o->exists = true;
    memcpy(o->target, path, strlen(path) + 1); /* within the limit: checked */
    return access(path, W_OK) == 0 ? RT_OK : fail(o, "cannot be written", errno);
}

static rt_status check(rt_output *o, const char *path, long *name_max)
{
    struct stat st;
    size_t len;
    init(o);
    if (!path || !*path)
        return RT_ERR_INVALID_ARGUMENT;
    if ((len = strlen(path)) > RT_OUTPUT_PATH_MAX) {
        o->why = "is too long a path";
        o->sys_errno = ENAMETOOLONG;
        return RT_ERR_TOO_LARGE;
    }
    memcpy(o->target, path, len + 1);
    *name_max = 255;
    if (resolve(o, &st) != RT_OK)
        return RT_ERR_IO;
    if (!o->exists && strcmp(o->target, path) != 0 && stat(path, &st) == 0) {
        /* a link to no path, which the kernel still follows (/proc's) */
        if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode))
            return check_stream(o, path);
        return fail(o, "is a symbolic link that cannot be followed to its file", 0);
    }
    if (o->exists) {
        if (S_ISDIR(st.st_mode))
            return fail(o, "is a directory", EISDIR);
        if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode))
            return check_stream(o, path);
        if (!S_ISREG(st.st_mode))
            return fail(o, "is not a regular file, FIFO or character device", 0);
        /* no write bit at all protects a file from root too, as with rm */
        errno = 0;
        if (access(o->target, W_OK) != 0 || (st.st_mode & 0222) == 0)
            return fail(o, "is write-protected", errno ? errno : EACCES);
        o->mode = (unsigned)(st.st_mode & 07777);
        o->uid = (long)st.st_uid;
        o->gid = (long)st.st_gid;
    }
    return check_dir(o, &st, name_max);
}

/* Creates the temporary exclusively: never over an existing file or link. */
static int create_temp(rt_output *o, long name_max)
{
    uint32_t salt = rti_hash32((uint32_t)getpid()) ^ rti_hash32((uint32_t)time(NULL)) ^
                    rti_hash32((uint32_t)(uintptr_t)o);
    int attempt, fd = -1;
    for (attempt = 0; attempt < MAX_TEMP_TRIES && fd < 0; attempt++) {
        temp_name(o, salt, attempt, name_max);
        /* a new file gets 0666 less the umask, as fopen would give it */
        fd = open(o->temp, O_WRONLY | O_CREAT | O_EXCL | O_NOCTTY, o->exists ? 0600 : 0666);
        if (fd < 0 && errno != EEXIST)
            break;
    }
    if (fd < 0) {
        o->temp[0] = '\0';
        return -1;
    }
    if (o->exists) {
        /* best effort: only root may give a file to another owner */
        if ((o->uid != (long)geteuid() || o->gid != (long)getegid()) &&
            fchown(fd, (uid_t)o->uid, (gid_t)o->gid) != 0)
            o->uid = o->gid = -1;
        (void)fchmod(fd, (mode_t)o->mode);
    }
    return fd;
}

rt_status rt_output_open(rt_output *o, const char *path)
{
    long name_max;
    rt_status st = check(o, path, &name_max);
    int fd, saved;
    if (st != RT_OK)
        return st;
    if (o->kind == RT_OUTPUT_STREAM)
        fd = open(o->target, O_WRONLY | O_NOCTTY);
    else
        fd = create_temp(o, name_max);
    if (fd < 0)
        return fail(o, o->kind == RT_OUTPUT_STREAM ? "cannot be opened" : "cannot have a temporary file made beside it",
                    errno);
    o->file = fdopen(fd, "wb");
    if (!o->file) {
        saved = errno;
        close(fd);
        rt_output_discard(o);
        return fail(o, "cannot be opened", saved);
    }
    return RT_OK;
}

static int sync_file(FILE *f)
{
    return fsync(fileno(f));
}

static int replace_file(const char *from, const char *to)
{
    return rename(from, to);
}

static int remove_temp(const char *temp)
{
    return unlink(temp);
}

#else /* plain C99, with a Windows branch */

#ifdef _WIN32
/* Windows: paths are UTF-8, given to the wide-character calls; the
 * temporary is created exclusively (CREATE_NEW), flushed to the disk and
 * moved over the target in one step (MoveFileExW replaces an existing file,
 * which rename() refuses there). */

/* path as UTF-16 in w (RT_OUTPUT_PATH_MAX + 1 units); false if it is not
 * UTF-8 or too long. */
static bool wide(const char *path, wchar_t *w)
{
    return rti_path_wide(path, w, RT_OUTPUT_PATH_MAX + 1);
}

/* The errno closest to the last Windows error, for messages. */
static int last_errno(void)
{
    switch (GetLastError()) {
    case ERROR_FILE_NOT_FOUND:
    case ERROR_PATH_NOT_FOUND: return ENOENT;
    case ERROR_ACCESS_DENIED:
    case ERROR_SHARING_VIOLATION: return EACCES;
    case ERROR_FILE_EXISTS:
    case ERROR_ALREADY_EXISTS: return EEXIST;
    case ERROR_FILENAME_EXCED_RANGE: return ENAMETOOLONG;
    case ERROR_INVALID_NAME: return EINVAL;
    case ERROR_DISK_FULL: return ENOSPC;
    }
    return EIO;
}

/* 1: path names a file or directory (*dir says which, *ro whether it is
 * read-only), 2: a device or pipe (NUL, CON, \\.\pipe\NAME), written where
 * it is, 0: nothing, -1: it cannot be examined (errno set). */
static int path_kind(const char *path, bool *dir, bool *ro)
{
    wchar_t w[RT_OUTPUT_PATH_MAX + 1];
    BY_HANDLE_FILE_INFORMATION info;
    HANDLE h;
    DWORD type;
    bool ok;
    *dir = *ro = false;
    if (!wide(path, w)) {
        errno = EINVAL;
        return -1;
    }
    /* opening a pipe would take one of its instances: not probed */
    if (wcsncmp(w, L"\\\\.\\pipe\\", 9) == 0)
        return 2;
    /* no access asked, every sharing allowed: only what the path names */
    h = CreateFileW(w, 0, FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, NULL, OPEN_EXISTING,
                    FILE_FLAG_BACKUP_SEMANTICS, NULL);
    if (h == INVALID_HANDLE_VALUE) {
        DWORD e = GetLastError();
        /* a file another process holds without sharing: its attributes */
        DWORD a = e == ERROR_SHARING_VIOLATION ? GetFileAttributesW(w) : INVALID_FILE_ATTRIBUTES;
        if (a != INVALID_FILE_ATTRIBUTES) {
            *dir = (a & FILE_ATTRIBUTE_DIRECTORY) != 0;
            *ro = (a & FILE_ATTRIBUTE_READONLY) != 0;
            return 1;
        }
        SetLastError(e);
        errno = last_errno();
        return e == ERROR_FILE_NOT_FOUND || e == ERROR_PATH_NOT_FOUND ? 0 : -1;
    }
    type = GetFileType(h);
    ok = type != FILE_TYPE_DISK || GetFileInformationByHandle(h, &info);
    if (!ok)
        errno = last_errno();
    CloseHandle(h);
    if (!ok)
        return -1;
    if (type != FILE_TYPE_DISK)
        return 2;
    *dir = (info.dwFileAttributes & FILE_ATTRIBUTE_DIRECTORY) != 0;
    *ro = (info.dwFileAttributes & FILE_ATTRIBUTE_READONLY) != 0;
    return 1;
}

/* A new file at path, opened for binary writing; NULL (errno set) if it
 * exists or cannot be made. */
static FILE *create_new(const char *path)
{
    wchar_t w[RT_OUTPUT_PATH_MAX + 1];
    HANDLE h;
    int fd;
    FILE *f;
    if (!wide(path, w)) {
        errno = EINVAL;
        return NULL;
    }
    h = CreateFileW(w, GENERIC_WRITE, 0, NULL, CREATE_NEW, FILE_ATTRIBUTE_NORMAL, NULL);
    if (h == INVALID_HANDLE_VALUE) {
        errno = last_errno();
        return NULL;
    }
    if ((fd = _open_osfhandle((intptr_t)h, _O_WRONLY | _O_BINARY)) < 0) {
        CloseHandle(h);
        DeleteFileW(w);
        errno = EIO;
        return NULL;
    }
    if ((f = _fdopen(fd, "wb")) == NULL) {
        _close(fd);
        DeleteFileW(w);
        errno = EIO;
    }
    return f;
}

/* Moves the temporary over the target. While another process has the
 * target open, or is itself replacing it, Windows refuses with "access
 * denied" or "sharing violation": that is retried for up to a second. */
static int replace_file(const char *from, const char *to)
{
    wchar_t wf[RT_OUTPUT_PATH_MAX + 1], wt[RT_OUTPUT_PATH_MAX + 1];
    int tries;
    if (!wide(from, wf) || !wide(to, wt)) {
        errno = EINVAL;
        return -1;
    }
    for (tries = 0; !MoveFileExW(wf, wt, MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH); tries++) {
        DWORD e = GetLastError();
        if ((e != ERROR_ACCESS_DENIED && e != ERROR_SHARING_VIOLATION) || tries == REPLACE_TRIES) {
            errno = last_errno();
            return -1;
        }
        Sleep(REPLACE_WAIT_MS);
    }
    return 0;
}

/* The checks of the target's directory: it exists and is a directory, and
 * the name fits its limit of 255 UTF-16 units. */
static rt_status check_dir(rt_output *o)
{
    char dir[RT_OUTPUT_PATH_MAX + 1];
    size_t dlen = dir_length(o->target);
    const char *base = o->target + dlen;
    bool is_dir, ro;
    int kind, units;
    if (dlen > 0) {
        /* without its final separator, unless that is the root ("\\", "C:\\") */
        memcpy(dir, o->target, dlen);
        dir[dlen > 1 && dir[dlen - 2] != ':' && dir[dlen - 1] != ':' ? dlen - 1 : dlen] = '\0';
        if ((kind = path_kind(dir, &is_dir, &ro)) <= 0)
            return fail(o, kind == 0 ? "is in a directory that does not exist" : "is in a directory that cannot be examined",
                        kind == 0 ? ENOENT : errno);
        if (!is_dir)
            return fail(o, "is in a path whose directory part is not a directory", ENOTDIR);
    }
    units = MultiByteToWideChar(CP_UTF8, MB_ERR_INVALID_CHARS, base, -1, NULL, 0);
    if (units <= 0)
        return fail(o, "is not a UTF-8 name", EINVAL);
    if (units - 1 > WINDOWS_NAME_MAX)
        return fail(o, "has a name too long for its directory", ENAMETOOLONG);
    return RT_OK;
}

static int sync_file(FILE *f)
{
    return FlushFileBuffers((HANDLE)_get_osfhandle(_fileno(f))) ? 0 : (errno = last_errno(), -1);
}

static int remove_temp(const char *temp)
{
    wchar_t w[RT_OUTPUT_PATH_MAX + 1];
    return wide(temp, w) && DeleteFileW(w) ? 0 : -1;
}

#else /* plain C99 */

/* As above, with what C99 has: whether fopen can read it, ... */
static int path_kind(const char *path, bool *dir, bool *ro)
{
    FILE *f = fopen(path, "rb");
    *dir = *ro = false;
    if (!f)
        return 0;
    fclose(f);
    return 1;
}

/* C99 has no exclusive create: a name fopen cannot read is taken as free */
static FILE *create_new(const char *path)
{
    FILE *probe = fopen(path, "rb");
    if (probe) {
        fclose(probe);
        errno = EEXIST;
        return NULL;
    }
    return fopen(path, "wb");
}

/* (where rename() replaces an existing file) */
static int replace_file(const char *from, const char *to)
{
    return rename(from, to);
}

/* (C99 cannot tell a directory from a file) */
static rt_status check_dir(rt_output *o)
{
    (void)o;
    return RT_OK;
}

static int sync_file(FILE *f)
{
    (void)f;
    return 0;
}

static int remove_temp(const char *temp)
{
    return remove(temp);
}

#endif

static rt_status check(rt_output *o, const char *path, long *name_max)
{
    size_t len;
    bool dir, ro;
    int kind;
    init(o);
    *name_max = 255;
    if (!path || !*path)
        return RT_ERR_INVALID_ARGUMENT;
    if ((len = strlen(path)) > RT_OUTPUT_PATH_MAX || dir_length(path) + 12 > RT_OUTPUT_PATH_MAX) {
        o->why = "is too long a path";
        return RT_ERR_TOO_LARGE;
    }
    memcpy(o->target, path, len + 1);
    if (dir_length(path) == len)
        return fail(o, "names a directory, not a file", 0);
    kind = path_kind(path, &dir, &ro);
    if (kind < 0)
        return fail(o, "cannot be examined", errno);
    if (kind == 2) {
        o->kind = RT_OUTPUT_STREAM;
        o->exists = true;
        return RT_OK;
    }
    if (kind > 0 && dir)
        return fail(o, "is a directory", EISDIR);
    if (kind > 0 && ro)
        return fail(o, "is write-protected", EACCES);
    o->exists = kind > 0;
    return check_dir(o);
}

rt_status rt_output_open(rt_output *o, const char *path)
{
    long name_max;
    rt_status st = check(o, path, &name_max);
    uint32_t salt = rti_hash32((uint32_t)time(NULL)) ^ rti_hash32((uint32_t)(uintptr_t)o);
    int attempt;
    if (st != RT_OK)
        return st;
    if (o->kind == RT_OUTPUT_STREAM) {
        o->file = rt_file_open(o->target, "wb");
        return o->file ? RT_OK : fail(o, "cannot be opened", errno);
    }
    for (attempt = 0; attempt < MAX_TEMP_TRIES && !o->file; attempt++) {
        temp_name(o, salt, attempt, name_max);
        errno = 0;
        o->file = create_new(o->temp);
        if (!o->file && errno != EEXIST)
            break;
    }
    if (!o->file) {
        o->temp[0] = '\0';
        return fail(o, "cannot have a temporary file made beside it", errno);
    }
    return RT_OK;
}

#endif

rt_status rt_output_check(const char *path, rt_output *o)
{
    long name_max;
    return check(o, path, &name_max);
}

rt_status rt_output_commit(rt_output *o)
{
    FILE *f = o->file;
    rt_status st = RT_OK;
    if (!f)
        return RT_ERR_INVALID_ARGUMENT;
    o->file = NULL;
    /* only a file needs syncing (a FIFO or device may refuse it), and a
     * file system that cannot sync says EINVAL: no failure */
    if (fflush(f) != 0 || ferror(f) || (o->kind == RT_OUTPUT_FILE && sync_file(f) != 0 && errno != EINVAL))
        st = fail(o, "cannot be written", errno);
    if (fclose(f) != 0 && st == RT_OK)
        st = fail(o, "cannot be written", errno);
    if (st == RT_OK && o->kind == RT_OUTPUT_FILE && replace_file(o->temp, o->target) != 0)
        st = fail(o, "cannot have its temporary file renamed into place", errno);
    if (st != RT_OK && o->temp[0])
        (void)remove_temp(o->temp);
    o->temp[0] = '\0';
    return st;
}

void rt_output_discard(rt_output *o)
{
    if (o->file)
        (void)fclose(o->file);
    o->file = NULL;
    if (o->temp[0])
        (void)remove_temp(o->temp);
    o->temp[0] = '\0';
}
