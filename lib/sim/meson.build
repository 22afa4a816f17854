# Time-domain simulator sources (part of libmmg-cal).
sim_sources = files()
