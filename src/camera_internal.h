/* rt_camera_set, saying why a camera is refused (check_internal.h). */
#ifndef RTI_CAMERA_INTERNAL_H
#define RTI_CAMERA_INTERNAL_H

#include "raytrace/camera.h"
#include "check_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

rt_status rti_camera_set(rt_camera *cam, rt_vec3 eye, rt_vec3 lookat, rt_vec3 up, rt_real fov_deg, rti_refusal *why);

RTI_HIDDEN_END

#endif
