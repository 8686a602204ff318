/* mgi_six_run (its own RK4 loop, phasor base) against the same closed
 * loop on the shared engine (sim_driver + sim_stepper RK4, base straight
 * from sin/cos): two implementations, one trajectory. */
#include "test_util.h"

#include <string.h>

#include "mgiso/six_sim.h"
#include "mgiso/units.h"

#define N_MAX 20000

typedef struct {
    double pose[N_MAX][6];
    bool have[N_MAX];
    double rate;
} track;

static void keep(void *ctx, const mgi_six_sample *s)
{
    track *k = ctx;
    long i = lround(s->t_s * k->rate);
    if (i >= 0 && i < N_MAX) {
        memcpy(k->pose[i], s->payload, sizeof k->pose[i]);
        k->have[i] = true;
    }
}

static void compare(mgi_six_scenario *sc)
{
    track *a = calloc(1, sizeof *a), *b = calloc(1, sizeof *b);
    mgi_six_summary sum;
    mgi_error err;
    a->rate = b->rate = (double)sc->ctrl.rate_hz;
    assert_int_equal(mgi_six_run(sc, 1, keep, a, &sum, &err), MGI_OK);
    assert_int_equal(mgi_six_run_engine(sc, 1, keep, b, &err), MGI_OK);
    int common = 0;
    double worst = 0, scale = 0;
    for (int i = 0; i < N_MAX; i++) {
        if (!a->have[i] || !b->have[i])
            continue;
        common++;
        for (int k = 0; k < 6; k++) {
            worst = fmax(worst, fabs(a->pose[i][k] - b->pose[i][k]));
            scale = fmax(scale, fabs(a->pose[i][k]));
        }
    }
    assert_true(common > 1000);
    assert_true(scale > 1e-5); /* it moved */
    if (!(worst < 1e-10))
        fail_msg("drivers differ by %.3g (motion %.3g)", worst, scale);
    free(a);
    free(b);
}

/* Lift-off from the stops in 1 g: contact, magnets, integral. */
static void liftoff_same(void **state)
{
    (void)state;
    mgi_six_scenario *sc = malloc(sizeof *sc);
    mgi_error err;
    assert_int_equal(mgi_six_scenario_default(sc, MGI_SIX_PROTOTYPE_9, &err), MGI_OK);
    sc->start_on_stops = true;
    sc->duration_s = 1.0;
    compare(sc);
    free(sc);
}

/* Levitating while the base translates and rotates. */
static void shaken_same(void **state)
{
    (void)state;
    mgi_six_scenario *sc = malloc(sizeof *sc);
    mgi_error err;
    assert_int_equal(mgi_six_scenario_default(sc, MGI_SIX_PUSH_PULL_12, &err), MGI_OK);
    assert_int_equal(mgi_six_env_add_sine(&sc->env, 0, 0.01 * MGI_G0_M_S2, 5.0, 0.3, &err), MGI_OK);
    assert_int_equal(mgi_six_env_add_sine(&sc->env, 5, 0.05, 3.0, 0.0, &err), MGI_OK);
    assert_int_equal(mgi_six_env_add_sine(&sc->env, 3, 0.02, 7.0, 1.0, &err), MGI_OK);
    sc->duration_s = 1.0;
    compare(sc);
    free(sc);
}

/* Plant integration converged at one RK4 step per 5 kHz period: eight
 * substeps move the lift-off trajectory (contact included) by < 1 um
 * against a 3.9 mm motion. */
static void substeps_converged(void **state)
{
    (void)state;
    mgi_six_scenario *sc = malloc(sizeof *sc);
    track *a = calloc(1, sizeof *a), *b = calloc(1, sizeof *b);
    mgi_six_summary sum;
    mgi_error err;
    assert_int_equal(mgi_six_scenario_default(sc, MGI_SIX_PROTOTYPE_9, &err), MGI_OK);
    sc->start_on_stops = true;
    sc->duration_s = 1.0;
    a->rate = b->rate = (double)sc->ctrl.rate_hz;
    assert_int_equal(mgi_six_run(sc, 1, keep, a, &sum, &err), MGI_OK);
    sc->substeps = 8;
    assert_int_equal(mgi_six_run(sc, 1, keep, b, &sum, &err), MGI_OK);
    double worst = 0;
    for (int i = 0; i < N_MAX; i++)
        if (a->have[i] && b->have[i])
            worst = fmax(worst, fabs(a->pose[i][2] - b->pose[i][2]));
    assert_true(worst > 0);
    assert_true(worst < 1e-6);
    free(a);
    free(b);
    free(sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(liftoff_same),
        cmocka_unit_test(shaken_same),
        cmocka_unit_test(substeps_converged),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
