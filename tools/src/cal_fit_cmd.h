/* `mmg-cal fit` (mmg-cal-fit.c), dispatched by mmg-cal.c. */
#ifndef MMG_TOOLS_CAL_FIT_CMD_H
#define MMG_TOOLS_CAL_FIT_CMD_H
/** Run `mmg-cal fit` with mmg-cal's argv (argv[1] is "fit"); returns the exit status. */
int mmg_cal_cmd_fit(int argc, char **argv);
#endif
