/* The library's version, as it was built (see raytrace/version.h). */
#include "raytrace/version.h"

const char *rt_version(void)
{
    return RT_VERSION_STRING;
}

int rt_version_number(void)
{
    return RT_VERSION_NUMBER;
}
