/*
 * The paper's case 2 flown by a 50 Hz control loop in C through libgvf_ffi (double): a circle
 * of 6 m around a target moving east at 0.3 m/s, two static obstacles, u = 1 m/s, 450 s.
 *
 * Each tick: update the obstacles' states at the step boundary, evaluate the law, and advance
 * the vehicle (the unicycle with RK4, the law evaluated at every stage, as gvf-sim's runner
 * does). Prints "k x y psi rate" for every step k (t = k dt), so that
 * `cargo run --release -p gvf-ffi --example c_matches_runner` can compare it with the Rust
 * runner on scenarios/paper-case2-moving-circle.toml.
 *
 * Build (see docs/c-abi.md):
 *   cargo build --release -p gvf-ffi
 *   cc -std=c99 -O2 -ffp-contract=off -Wall -Wextra -Werror -Iinclude examples/c/case2.c \
 *      target/release/libgvf_ffi.a -lm -lpthread -ldl -o target/case2-c
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gvf.h"

#define PI 3.14159265358979323846
#define N_OBSTACLES 2

static const double DT = 0.02;      /* 50 Hz */
static const long STEPS = 22500;    /* 450 s */
static const double SPEED = 1.0;    /* m/s */

/* Wraps an angle into [-pi, pi), as the Rust integrator does. */
static double wrap(double a) {
    double x = fmod(a + PI, 2.0 * PI);
    if (x < 0.0) {
        x += 2.0 * PI;
    }
    return x - PI;
}

static void fail(const char *what, const GvfError *e) {
    fprintf(stderr, "error: %s: %s: %s\n", what, e->parameter, gvf_status_message(e->status));
    exit(2);
}

/* The commanded turn rate at (t, s), the obstacle states held. */
static double rate(const GvfLawF64 *law, double t, const GvfStateF64 *s,
                   const GvfObstacleState *states) {
    GvfEvaluationF64 out;
    GvfError e;
    if (gvf_f64_evaluate(law, t, s, states, N_OBSTACLES, NULL, 0, &out, &e) != GVF_STATUS_OK) {
        fail("evaluate", &e);
    }
    return out.rate;
}

/* s + h k (k = {x_dot, y_dot, psi_dot}). */
static GvfStateF64 shift(const GvfStateF64 *s, const double k[3], double h) {
    GvfStateF64 r = {{s->position[0] + k[0] * h, s->position[1] + k[1] * h}, s->heading + k[2] * h};
    return r;
}

/* The unicycle without wind: eta_dot = u m(psi), psi_dot = r. */
static void derivative(const GvfStateF64 *s, double r, double k[3]) {
    k[0] = cos(s->heading) * SPEED;
    k[1] = sin(s->heading) * SPEED;
    k[2] = r;
}

int main(void) {
    GvfConfigF64 config = gvf_f64_config_default(); /* case-2 gains, l_p = 100, l_o = 1 */
    config.path.kind = GVF_PATH_CIRCLE;
    config.path.radius = 6.0;
    config.target.velocity[0] = 0.3;
    config.speed = SPEED;

    const GvfObstacleF64 obstacles[N_OBSTACLES] = {
        {.center = {30.0, 20.0}, .reactive_radius = 8.0, .repulsive_radius = 3.0,
         .circulation = GVF_CIRCULATION_CCW},
        {.center = {40.0, 50.0}, .reactive_radius = 6.0, .repulsive_radius = 2.0,
         .circulation = GVF_CIRCULATION_CCW},
    };

    static GvfLawF64 law; /* caller-owned storage: no heap */
    GvfError e;
    if (gvf_f64_init(&law, &config, obstacles, N_OBSTACLES, &e) != GVF_STATUS_OK) {
        fail("init", &e);
    }
    /* Every call checks the law's seal; verify checks every word (call it after copying a law
     * into place, e.g. from flash or a link, and at boot). */
    if (gvf_f64_verify(&law, &e) != GVF_STATUS_OK) {
        fail("verify", &e);
    }

    GvfObstacleState states[N_OBSTACLES] = {{0}}; /* zero: nothing latched */
    GvfStateF64 s = {{45.0, 65.0}, -1.5708};

    for (long k = 0; k <= STEPS; k++) {
        double t = (double)k * DT;
        if (gvf_f64_update_states(&law, t, &s, states, N_OBSTACLES, NULL, &e) != GVF_STATUS_OK) {
            fail("update_states", &e);
        }
        double r = rate(&law, t, &s, states);
        printf("%ld %.17g %.17g %.17g %.17g\n", k, s.position[0], s.position[1], s.heading, r);
        if (k == STEPS) {
            break;
        }
        /* Classical RK4 with the law evaluated at every stage. */
        double half = DT * 0.5, k1[3], k2[3], k3[3], k4[3];
        derivative(&s, r, k1);
        GvfStateF64 s2 = shift(&s, k1, half);
        derivative(&s2, rate(&law, t + half, &s2, states), k2);
        GvfStateF64 s3 = shift(&s, k2, half);
        derivative(&s3, rate(&law, t + half, &s3, states), k3);
        GvfStateF64 s4 = shift(&s, k3, DT);
        derivative(&s4, rate(&law, t + DT, &s4, states), k4);
        double sixth = DT / 6.0;
        s.position[0] += (k1[0] + k2[0] * 2.0 + k3[0] * 2.0 + k4[0]) * sixth;
        s.position[1] += (k1[1] + k2[1] * 2.0 + k3[1] * 2.0 + k4[1]) * sixth;
        s.heading = wrap(s.heading + (k1[2] + k2[2] * 2.0 + k3[2] * 2.0 + k4[2]) * sixth);
    }
    return 0;
}
