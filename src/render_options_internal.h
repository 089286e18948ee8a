/* rt_render_options_check, saying why options are refused (check_internal.h). */
#ifndef RTI_RENDER_OPTIONS_INTERNAL_H
#define RTI_RENDER_OPTIONS_INTERNAL_H

#include "raytrace/render_options.h"
#include "check_internal.h"
#include "hidden_internal.h"

RTI_HIDDEN_BEGIN

rt_status rti_render_options_valid(const rt_render_options *o, rti_refusal *why);

RTI_HIDDEN_END

#endif
