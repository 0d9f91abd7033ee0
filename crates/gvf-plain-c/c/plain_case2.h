/* The plain C reference of the case-2 law (plain_case2.c). */
#ifndef PLAIN_CASE2_H
#define PLAIN_CASE2_H

/* The commanded turn rate (rad/s) at time t (s), position (x, y) (m) and heading psi (rad). */
double plain_case2_rate(double t, double x, double y, double psi);

#endif
