/* Earth-rate geometry (DESIGN section 2): NED, ZYX Euler angles of the body
 * at the current position, yaw y = ψ + β, pitch θ, roll φ;
 * ω_N = ω_E cos L, ω_D = −ω_E sin L and
 *   Φ̇y = ω_N (cos y sin θ sin φ − sin y cos φ) + ω_D cos θ sin φ. */
#ifndef MMG_MODEL_GEOMETRY_H
#define MMG_MODEL_GEOMETRY_H

#define MMG_EARTH_RATE 7.2921150e-5 /* rad/s */

/* Sense-axis Earth rate for heading psi at turntable angle beta. */
double mmg_earth_rate_y(double psi, double beta, double lat, double roll, double pitch);

/* Linear form in (cos ψ, sin ψ): Φ̇y = ω_N (c cos ψ + s sin ψ) + vert.
 * Level: c = −sin β, s = −cos β, vert = 0. */
void mmg_geometry_coeffs(double beta, double lat, double roll, double pitch, double *c,
                         double *s, double *vert);

#endif
