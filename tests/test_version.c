/* The version: the header's string is its three numbers, the number is
 * MAJOR * 10000 + MINOR * 100 + PATCH, and the library built from these
 * headers reports the same. */
#include <stdio.h>
#include <string.h>
#include "check.h"
#include "raytrace.h"

static void test_the_version_string_is_its_three_numbers(void)
{
    char text[64];
    snprintf(text, sizeof text, "%d.%d.%d", RT_VERSION_MAJOR, RT_VERSION_MINOR, RT_VERSION_PATCH);
    CHECK(strcmp(RT_VERSION_STRING, text) == 0);
    CHECK(strcmp(RT_VERSION, RT_VERSION_STRING) == 0);
    CHECK(RT_VERSION_NUMBER == RT_VERSION_MAJOR * 10000 + RT_VERSION_MINOR * 100 + RT_VERSION_PATCH);
    CHECK(RT_VERSION_MINOR < 100 && RT_VERSION_PATCH < 100);
}

static void test_the_library_reports_the_headers_version(void)
{
    CHECK(strcmp(rt_version(), RT_VERSION_STRING) == 0);
    CHECK(rt_version_number() == RT_VERSION_NUMBER);
}

int main(void)
{
    RUN(test_the_version_string_is_its_three_numbers);
    RUN(test_the_library_reports_the_headers_version);
    return check_summary("test_version");
}
