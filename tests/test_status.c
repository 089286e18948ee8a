/* rt_status_string: every status has its own message. */
#include <string.h>
#include "check.h"
#include "raytrace.h"

static void test_every_status_has_a_distinct_message(void)
{
    static const rt_status all[] = {RT_OK, RT_ERR_NO_MEMORY, RT_ERR_INVALID_ARGUMENT, RT_ERR_TOO_LARGE,
                                    RT_ERR_NOT_COMMITTED, RT_ERR_IO, RT_ERR_FORMAT, RT_ERR_PARSE,
                                    RT_ERR_CANCELLED, RT_ERR_INPUT_TOO_LARGE};
    size_t n = sizeof all / sizeof all[0], i, j;
    for (i = 0; i < n; i++) {
        const char *m = rt_status_string(all[i]);
        CHECK(m != NULL && m[0] != '\0');
        for (j = 0; j < i; j++)
            CHECK(strcmp(m, rt_status_string(all[j])) != 0);
    }
    CHECK(strcmp(rt_status_string(RT_ERR_NO_MEMORY), "out of memory") == 0);
    CHECK(strcmp(rt_status_string(RT_ERR_INPUT_TOO_LARGE), "input larger than the byte limit") == 0);
}

static void test_an_unknown_status_still_gets_a_message(void)
{
    const char *m = rt_status_string((rt_status)999);
    CHECK(m != NULL && strcmp(m, "unknown status") == 0);
}

int main(void)
{
    RUN(test_every_status_has_a_distinct_message);
    RUN(test_an_unknown_status_still_gets_a_message);
    return check_summary("test_status");
}
