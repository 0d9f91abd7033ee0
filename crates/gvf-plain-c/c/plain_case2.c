/*
 * The paper's case-2 composite law written plainly in C, as a first implementation would be
 * (guidance-math.md: the path law (19), the avoidance law (25), the bump blend (27)-(29)):
 * a circle of 6 m around a target moving east at 0.3 m/s, two static counter-clockwise
 * obstacles, u = 1 m/s, no wind, gains k_p1 = k_o1 = 0.1, k_p2 = k_o2 = 1, l_p = 100, l_o = 1.
 * No tricks: the C library's sin, cos and exp, doubles throughout. It is the reference that
 * crates/gvf-plain-c times gvf's C ABI against (benches/versus_c.rs); its tests check that
 * both give the same commanded rate.
 */
#include <math.h>

#include "plain_case2.h"

#define SPEED 1.0
#define TARGET_VX 0.3
#define RADIUS 6.0
#define K_P1 0.1
#define K_P2 1.0
#define K_O1 0.1
#define K_O2 1.0
#define L_P 100.0
#define L_O 1.0

struct obstacle {
    double cx, cy, r1, r2;
};

static const struct obstacle OBSTACLES[2] = {{30.0, 20.0, 8.0, 3.0}, {40.0, 50.0, 6.0, 2.0}};

/* sqrt of the double machine epsilon: gvf's default singularity threshold. */
static const double EPS = 1.4901161193847656e-08;

static double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

/*
 * The turn rate that aligns the heading with the field m_d = s E n - k1 phi n of a level set
 * with gradient n and Hessian 2 I, seen with relative velocity (vx, vy):
 * r = |v|^2 (psi_dot_d - k2 sin(angle from m_d to v)) / (u v . m), 0 where singular.
 */
static double field_rate(double phi, double nx, double ny, double vx, double vy, double mx,
                         double my, double k1, double k2) {
    double mdx = -ny - k1 * phi * nx;
    double mdy = nx - k1 * phi * ny;
    /* d/dt m_d = (E - k1 phi I) H v - k1 (n . v) n, H = 2 I */
    double hx = 2.0 * vx, hy = 2.0 * vy;
    double ndv = nx * vx + ny * vy;
    double mddx = -hy - k1 * phi * hx - k1 * ndv * nx;
    double mddy = hx - k1 * phi * hy - k1 * ndv * ny;
    double md2 = mdx * mdx + mdy * mdy;
    double v2 = vx * vx + vy * vy;
    double den = SPEED * (vx * mx + vy * my);
    if (nx * nx + ny * ny < EPS * EPS || md2 < EPS * EPS || v2 < EPS * EPS ||
        den <= EPS * SPEED * SPEED) {
        return 0.0;
    }
    double psi_dot = cross(mdx, mdy, mddx, mddy) / md2;
    double sin_err = cross(mdx, mdy, vx, vy) / sqrt(md2 * v2);
    return v2 * (psi_dot - k2 * sin_err) / den;
}

double plain_case2_rate(double t, double x, double y, double psi) {
    double mx = cos(psi), my = sin(psi);

    /* Path law (19): p = eta - eta_T(t), phi = |p|^2 - R^2, n = 2 p, m_pr = u m - v_T. */
    double px = x - TARGET_VX * t, py = y;
    double phi = px * px + py * py - RADIUS * RADIUS;
    double r_pd = field_rate(phi, 2.0 * px, 2.0 * py, SPEED * mx - TARGET_VX, SPEED * my, mx,
                             my, K_P1, K_P2);

    /* Avoidance (25) and blend (27)-(29), the active obstacles sharing 1 - W_p by S_o. */
    double w_p = 1.0, sum_so = 0.0, sum_so_r = 0.0;
    for (int i = 0; i < 2; i++) {
        const struct obstacle *o = &OBSTACLES[i];
        double qx = x - o->cx, qy = y - o->cy;
        double phi_o = qx * qx + qy * qy - o->r1 * o->r1;
        if (phi_o >= 0.0) {
            continue;
        }
        double c = o->r2 * o->r2 - o->r1 * o->r1;
        double r_od = field_rate(phi_o, 2.0 * qx, 2.0 * qy, SPEED * mx, SPEED * my, mx, my, K_O1,
                                 K_O2);
        double s_p = 0.0;
        if (phi_o > c) {
            double f_p = exp(-L_P / (phi_o - c));
            double f_o = exp(-L_O / (-phi_o));
            s_p = f_p / (f_p + f_o);
        }
        w_p *= s_p;
        sum_so += 1.0 - s_p;
        sum_so_r += (1.0 - s_p) * r_od;
    }
    if (sum_so > 0.0) {
        return w_p * r_pd + (1.0 - w_p) * (sum_so_r / sum_so);
    }
    return r_pd;
}
