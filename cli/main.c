/* placeholder until the CLI lands */
#include <stdio.h>
#include "raytrace.h"
#include "seed_scene.h"
int main(void)
{
    fputs(rt_cli_seed_scene, stdout);
    return 0;
}
