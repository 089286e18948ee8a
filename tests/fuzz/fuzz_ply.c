/* libFuzzer target: the PLY reader (rt_mesh_parse_ply) on any bytes; a mesh
 * it reads is placed in a scene and committed (fuzz_mesh.h). */
#include "fuzz_mesh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_mesh(rt_mesh_parse_ply, data, size);
}
