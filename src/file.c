/* Opening files by UTF-8 name (raytrace/file.h, file_internal.h). */
#include <errno.h>
#include "file_internal.h"
#ifdef _WIN32
#include <windows.h>
#endif

#ifdef _WIN32

bool rti_path_wide(const char *path, wchar_t *w, size_t n)
{
    return n <= 0x7fffffff && MultiByteToWideChar(CP_UTF8, MB_ERR_INVALID_CHARS, path, -1, w, (int)n) > 0;
}

FILE *rt_file_open(const char *path, const char *mode)
{
    wchar_t wpath[4096], wmode[8];
    size_t i;
    for (i = 0; mode[i] && i + 1 < sizeof wmode / sizeof wmode[0]; i++)
        wmode[i] = (wchar_t)(unsigned char)mode[i];
    wmode[i] = 0;
    if (!rti_path_wide(path, wpath, sizeof wpath / sizeof wpath[0])) {
        errno = EINVAL;
        return NULL;
    }
    return _wfopen(wpath, wmode);
}

#else

FILE *rt_file_open(const char *path, const char *mode)
{
    return fopen(path, mode);
}

#endif
