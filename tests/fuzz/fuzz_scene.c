/* libFuzzer target: the scene parser (rt_scene_parse_buffer) on any bytes;
 * whatever parses is also rendered tiny, so a scene the parser accepts can
 * never make the tracer misbehave. */
#include <stddef.h>
#include <stdint.h>
#include "raytrace.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rt_scene *scene = NULL;
    rt_render_job job;
    rt_error err;
    char msg[600];
    rt_status st = rt_scene_parse_buffer((const char *)data, size, "fuzz.scene", NULL, &scene, &job, &err);
    if (st != RT_OK) {
        rt_error_format(&err, msg, sizeof msg);
        return 0;
    }
    {
        rt_image img;
        job.options.width = 4;
        job.options.height = 3;
        job.options.spp = 1;
        if (rt_render(scene, &job, &img, NULL) == RT_OK)
            rt_image_free(&img);
    }
    rt_scene_destroy(scene);
    return 0;
}
