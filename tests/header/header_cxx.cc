// The public headers compile as C++ and link through extern "C".
#include "mmg/mmg.h"
#include "mmg/cal.h"
#include "mmg/sim.h"

int main()
{
    mmg_config c;
    mmg *h = nullptr;
    if (mmg_config_init(&c) != MMG_OK || mmg_create(&c, &h) != MMG_OK)
        return 1;
    mmg_destroy(h);
    return mmg_version() == MMG_VERSION_NUMBER ? 0 : 1;
}
