/* Names of the status codes. */
#include "raytrace/status.h"

const char *rt_status_string(rt_status st)
{
    switch (st) {
    case RT_OK: return "success";
    case RT_ERR_NO_MEMORY: return "out of memory";
    case RT_ERR_INVALID_ARGUMENT: return "invalid argument";
    case RT_ERR_TOO_LARGE: return "size too large";
    case RT_ERR_NOT_COMMITTED: return "scene not committed";
    case RT_ERR_IO: return "input/output error";
    case RT_ERR_FORMAT: return "malformed or unsupported image file";
    case RT_ERR_PARSE: return "malformed scene file";
    case RT_ERR_CANCELLED: return "cancelled";
    case RT_ERR_INPUT_TOO_LARGE: return "input larger than the byte limit";
    }
    return "unknown status";
}
