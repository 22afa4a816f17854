/* The public headers compile on their own as C99 -pedantic and as C11. */
#include "mmg/mmg.h"
#include "mmg/cal.h"
#include "mmg/sim.h"

int main(void)
{
    mmg_config c;
    mmg_azimuth a;
    mmg_cal_response r;
    mmg_sim_params s;
    (void)r;
    (void)s;
    a.struct_size = sizeof(a);
    return mmg_config_init(&c) == MMG_OK && mmg_version() == MMG_VERSION_NUMBER ? 0 : 1;
}
