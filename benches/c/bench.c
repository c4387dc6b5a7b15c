/* Timings and instruction counts of the generated C for the UR10, in the
 * same loop as ur10-generated/examples/timing.rs times the Rust functions
 * (benches/c/run.sh builds and runs both).
 *
 *   bench time [REPEATS ITERS]   per function: REPEATS runs of ITERS calls,
 *                                median and minimum ns per call (TSV)
 *   bench count FUNCTION N       N calls of FUNCTION, for callgrind
 *
 * Every call's inputs and outputs pass through an empty asm barrier
 * (GNU C), so nothing is hoisted out of the loop or dropped. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ur10.h"

static const double Q[6] = {0.3, -1.1, 1.4, -0.7, 0.9, 0.2};
static const double QD[6] = {0.5, -0.4, 0.8, 1.2, -0.9, 1.5};
static const double QDD[6] = {1.0, -2.0, 3.0, -1.5, 2.5, -3.0};
static const double TAU[6] = {20.0, -80.0, -30.0, 5.0, 2.0, 1.0};

static double q[6], qd[6], qdd[6], tau[6];
static float qf[6], qdf[6], qddf[6];
static double o1[6][6], o2[6][6], o3[6][6], o4[6][6], t[4][4], v[6];
static float vf[6];
static ur10_AllTerms terms;

#define ESCAPE(p) __asm__ __volatile__("" : : "g"(p) : "memory")

static void forward_kinematics(void) { ur10_forward_kinematics(q, t); ESCAPE(t); }
static void jacobian(void) { ur10_jacobian(q, o1); ESCAPE(o1); }
static void torques(void) { ur10_torques(q, qd, qdd, v); ESCAPE(v); }
static void gravity(void) { ur10_gravity(q, v); ESCAPE(v); }
static void mass_matrix(void) { ur10_mass_matrix(q, o1); ESCAPE(o1); }
static void bias(void) { ur10_bias(q, qd, v); ESCAPE(v); }
static void forward_dynamics(void) { ur10_forward_dynamics(q, qd, tau, v); ESCAPE(v); }
static void torques_derivatives(void) { ur10_torques_derivatives(q, qd, qdd, v, o1, o2); ESCAPE(v); ESCAPE(o1); ESCAPE(o2); }
static void forward_dynamics_derivatives(void)
{
    ur10_forward_dynamics_derivatives(q, qd, tau, v, o1, o2, o3);
    ESCAPE(v); ESCAPE(o1); ESCAPE(o2); ESCAPE(o3);
}
static void mass_matrix_inverse(void) { ur10_mass_matrix_inverse(q, o4); ESCAPE(o4); }
static void coriolis_matrix(void) { ur10_coriolis_matrix(q, qd, o1); ESCAPE(o1); }
static void jacobian_dot(void) { ur10_jacobian_dot(q, qd, o1); ESCAPE(o1); }
static void jacobian_dot_qd(void) { ur10_jacobian_dot_qd(q, qd, v); ESCAPE(v); }
static void all_terms(void) { ur10_all_terms(q, qd, &terms); ESCAPE(&terms); }
static void torques_f32(void) { ur10_torques_f32(qf, qdf, qddf, vf); ESCAPE(vf); }

static const struct { const char *name; void (*f)(void); } FUNCTIONS[] = {
    {"forward_kinematics", forward_kinematics}, {"jacobian", jacobian}, {"torques", torques},
    {"gravity", gravity}, {"mass_matrix", mass_matrix}, {"bias", bias},
    {"forward_dynamics", forward_dynamics}, {"torques_derivatives", torques_derivatives},
    {"forward_dynamics_derivatives", forward_dynamics_derivatives},
    {"mass_matrix_inverse", mass_matrix_inverse}, {"coriolis_matrix", coriolis_matrix},
    {"jacobian_dot", jacobian_dot}, {"jacobian_dot_qd", jacobian_dot_qd}, {"all_terms", all_terms},
    {"f32::torques", torques_f32},
};
#define COUNT (sizeof FUNCTIONS / sizeof FUNCTIONS[0])

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    size_t k;
    int i;
    memcpy(q, Q, sizeof q); memcpy(qd, QD, sizeof qd); memcpy(qdd, QDD, sizeof qdd); memcpy(tau, TAU, sizeof tau);
    for (i = 0; i < 6; i++) { qf[i] = (float)Q[i]; qdf[i] = (float)QD[i]; qddf[i] = (float)QDD[i]; }
    ESCAPE(q); ESCAPE(qd); ESCAPE(qdd); ESCAPE(tau); ESCAPE(qf); ESCAPE(qdf); ESCAPE(qddf);
    if (argc == 4 && strcmp(argv[1], "count") == 0) {
        long n = atol(argv[3]), j;
        for (k = 0; k < COUNT; k++) {
            if (strcmp(FUNCTIONS[k].name, argv[2]) == 0) {
                for (j = 0; j < n; j++) FUNCTIONS[k].f();
                return 0;
            }
        }
        fprintf(stderr, "unknown function %s\n", argv[2]);
        return 1;
    }
    if (argc >= 2 && strcmp(argv[1], "time") == 0) {
        int repeats = argc > 2 ? atoi(argv[2]) : 21;
        long iters = argc > 3 ? atol(argv[3]) : 100000, j;
        double *ns = malloc(sizeof(double) * (size_t)(repeats > 0 ? repeats : 1));
        if (ns == NULL || repeats < 1) return 1;
        for (k = 0; k < COUNT; k++) {
            for (j = 0; j < iters / 10; j++) FUNCTIONS[k].f(); /* warm-up */
            for (i = 0; i < repeats; i++) {
                double t0 = now_ns();
                for (j = 0; j < iters; j++) FUNCTIONS[k].f();
                ns[i] = (now_ns() - t0) / (double)iters;
            }
            qsort(ns, (size_t)repeats, sizeof(double), by_value);
            printf("BENCH\t%s\t%.1f\t%.1f\n", FUNCTIONS[k].name, ns[repeats / 2], ns[0]);
            fflush(stdout);
        }
        free(ns);
        return 0;
    }
    fprintf(stderr, "usage: bench time [REPEATS ITERS] | bench count FUNCTION N\n");
    return 1;
}
