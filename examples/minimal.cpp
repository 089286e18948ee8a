// minimal.cpp: the scene of minimal.c, from C++ (the headers declare the
// API extern "C", so a C++ program links the C library as it is).
//   c++ -std=c++11 minimal.cpp $(pkg-config --cflags --libs raytrace) -o minimal_cpp
//   ./minimal_cpp [out.ppm]                             (default minimal.ppm)
#include <cstdio>
#include <memory>
#include <raytrace.h>

namespace {

// True if st is RT_OK; else says which call failed and why.
bool ok(rt_status st, const char *call)
{
    if (st != RT_OK)
        std::fprintf(stderr, "minimal_cpp: %s: %s\n", call, rt_status_string(st));
    return st == RT_OK;
}

struct scene_free {
    void operator()(rt_scene *s) const { rt_scene_destroy(s); }
};

// An image freed when it goes out of scope.
struct image {
    rt_image img{};
    ~image() { rt_image_free(&img); }
};

} // namespace

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "minimal.ppm";
    rt_material red = rt_material_rough(rt_vec3_make(0.5, 0.1, 0.1), rt_vec3_splat(1), 40);
    rt_material glass = rt_material_refractive(1.5);
    rt_material grey = rt_material_rough(rt_vec3_splat(0.2), rt_vec3_splat(0), 1);
    rt_sphere a = {{-0.6, 0, 0}, 0.5, 0}, b = {{0.6, 0, 0.3}, 0.5, 1};
    rt_plane floor = {{0, -0.5, 0}, {0, 1, 0}, 2};
    rt_scene *raw = nullptr;
    if (!ok(rt_scene_create(&raw, nullptr), "rt_scene_create"))
        return 1;
    std::unique_ptr<rt_scene, scene_free> scene(raw);
    rt_render_job job;
    image out;
    bool done = ok(rt_scene_add_material(raw, &red, &a.material), "rt_scene_add_material") &&
                ok(rt_scene_add_material(raw, &glass, &b.material), "rt_scene_add_material") &&
                ok(rt_scene_add_material(raw, &grey, &floor.material), "rt_scene_add_material") &&
                ok(rt_scene_add_sphere(raw, a), "rt_scene_add_sphere") &&
                ok(rt_scene_add_sphere(raw, b), "rt_scene_add_sphere") &&
                ok(rt_scene_add_plane(raw, floor), "rt_scene_add_plane") &&
                ok(rt_scene_add_light(raw, rt_light_directional(rt_vec3_make(1, 1, 1), rt_vec3_splat(2))),
                   "rt_scene_add_light") &&
                ok(rt_scene_set_ambient(raw, rt_vec3_splat(0.3)), "rt_scene_set_ambient") &&
                ok(rt_scene_commit(raw), "rt_scene_commit");
    if (!done)
        return 1;
    rt_render_job_default(&job);
    if (!ok(rt_camera_set(&job.camera, rt_vec3_make(0, 0.5, 3), rt_vec3_splat(0), rt_vec3_make(0, 1, 0), 45),
            "rt_camera_set"))
        return 1;
    job.options.width = 320;
    job.options.height = 240;
    return ok(rt_render(raw, &job, &out.img, nullptr), "rt_render") &&
                   ok(rt_image_write_ppm(&out.img, path, RT_ENCODING_SRGB), "rt_image_write_ppm")
               ? 0
               : 1;
}
