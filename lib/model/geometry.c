#include "model/geometry.h"

#include <math.h>

double mmg_earth_rate_y(double psi, double beta, double lat, double roll, double pitch)
{
    double y = psi + beta;
    double wn = MMG_EARTH_RATE * cos(lat), wd = -MMG_EARTH_RATE * sin(lat);
    return wn * (cos(y) * sin(pitch) * sin(roll) - sin(y) * cos(roll)) +
           wd * cos(pitch) * sin(roll);
}

void mmg_geometry_coeffs(double beta, double lat, double roll, double pitch, double *c,
                         double *s, double *vert)
{
    double A = sin(pitch) * sin(roll), B = -cos(roll);
    *c = A * cos(beta) + B * sin(beta);
    *s = -A * sin(beta) + B * cos(beta);
    *vert = -MMG_EARTH_RATE * sin(lat) * cos(pitch) * sin(roll);
}
