/* Spawning secondary rays without self-intersection (the origin's rule is
 * in ray_internal.h). */
#include "ray_internal.h"

rt_ray rt_ray_spawn(const rt_hit *hit, rt_vec3 dir)
{
    return rt_ray_make(rti_spawn_origin(hit->point, hit->normal, hit->error, dir), dir);
}
