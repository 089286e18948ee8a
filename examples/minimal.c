/* minimal.c: a red and a glass sphere on a grey floor under one light,
 * rendered to a PPM.
 *   cc minimal.c $(pkg-config --cflags --libs raytrace) -o minimal
 *   ./minimal [out.ppm]                                  (default minimal.ppm) */
#include <stdio.h>
#include <raytrace.h>

/* Runs a library call; on failure says which and why, and stops. */
#define TRY(call) do { rt_status st_ = (call); if (st_ != RT_OK) { \
    fprintf(stderr, "minimal: %s: %s\n", #call, rt_status_string(st_)); goto done; } } while (0)

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "minimal.ppm";
    rt_material red = rt_material_rough(rt_vec3_make(0.5, 0.1, 0.1), rt_vec3_splat(1), 40);
    rt_material glass = rt_material_refractive(1.5);
    rt_material grey = rt_material_rough(rt_vec3_splat(0.2), rt_vec3_splat(0), 1);
    rt_sphere a = {{-0.6, 0, 0}, 0.5, 0}, b = {{0.6, 0, 0.3}, 0.5, 1};
    rt_plane floor = {{0, -0.5, 0}, {0, 1, 0}, 2};
    rt_scene *scene = NULL;
    rt_render_job job; /* how to look at the scene: camera and options */
    rt_image img;
    int status = 1;
    img.pixels = NULL;
    TRY(rt_scene_create(&scene, NULL));
    TRY(rt_scene_add_material(scene, &red, &a.material));   /* ids 0, 1, 2 */
    TRY(rt_scene_add_material(scene, &glass, &b.material));
    TRY(rt_scene_add_material(scene, &grey, &floor.material));
    TRY(rt_scene_add_sphere(scene, a));
    TRY(rt_scene_add_sphere(scene, b));
    TRY(rt_scene_add_plane(scene, floor));
    TRY(rt_scene_add_light(scene, rt_light_directional(rt_vec3_make(1, 1, 1), rt_vec3_splat(2))));
    TRY(rt_scene_set_ambient(scene, rt_vec3_splat(0.3)));
    TRY(rt_scene_commit(scene));
    rt_render_job_default(&job);
    TRY(rt_camera_set(&job.camera, rt_vec3_make(0, 0.5, 3), rt_vec3_splat(0), rt_vec3_make(0, 1, 0), 45));
    job.options.width = 320;
    job.options.height = 240;
    TRY(rt_render(scene, &job, &img, NULL));
    TRY(rt_image_write_ppm(&img, path, RT_ENCODING_SRGB));
    status = 0;
done:
    rt_image_free(&img);
    rt_scene_destroy(scene);
    return status;
}
