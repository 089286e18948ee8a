/* rt_vec3's operations are all inline in raytrace/vec3.h; this unit checks
 * that the header stands alone. */
#include "raytrace/vec3.h"

typedef int rt_vec3_header_compiles;
