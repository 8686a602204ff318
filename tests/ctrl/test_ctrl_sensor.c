/* Sensor guard: NaN/Inf and range rejection with hold, stuck detection. */
#include "ctrl_test.h"

#include "mgiso/ctrl_sensor.h"

static void test_hold_and_flags(void **st)
{
    (void)st;
    mgi_sensor s;
    assert_int_equal(mgi_sensor_init(&s, MGI_R(3e-3), MGI_R(1e-3), MGI_R(6e-3), 0), MGI_CTRL_OK);
    /* Before any good sample the initial value is held. */
    assert_close((double)mgi_sensor_step(&s, (mgi_real)NAN), 3e-3, 1e-6, 0.0);
    assert_int_equal(s.flags, MGI_SENSOR_NANINF);
    assert_close((double)mgi_sensor_step(&s, MGI_R(4e-3)), 4e-3, 1e-6, 0.0);
    assert_int_equal(s.flags, 0);
    assert_close((double)mgi_sensor_step(&s, (mgi_real)INFINITY), 4e-3, 1e-6, 0.0);
    assert_int_equal(s.flags, MGI_SENSOR_NANINF);
    assert_close((double)mgi_sensor_step(&s, MGI_R(9e-3)), 4e-3, 1e-6, 0.0);
    assert_int_equal(s.flags, MGI_SENSOR_RANGE);
    assert_close((double)mgi_sensor_step(&s, MGI_R(2e-3)), 2e-3, 1e-6, 0.0);
    assert_int_equal(s.flags, 0);
}

static void test_stuck(void **st)
{
    (void)st;
    mgi_sensor s;
    assert_int_equal(mgi_sensor_init(&s, 0, 1, 0, 5), MGI_CTRL_OK); /* no range check */
    for (int n = 0; n < 20; n++) {
        mgi_sensor_step(&s, (mgi_real)(0.001 * n)); /* live: changes */
        assert_int_equal(s.flags, 0);
    }
    for (int n = 0; n < 4; n++) {
        mgi_sensor_step(&s, MGI_R(0.5));
        assert_int_equal(s.flags, 0);
    }
    mgi_sensor_step(&s, MGI_R(0.5)); /* 5th identical reading */
    assert_int_equal(s.flags, MGI_SENSOR_STUCK);
    mgi_sensor_step(&s, MGI_R(0.5));
    assert_int_equal(s.flags, MGI_SENSOR_STUCK);
    mgi_sensor_step(&s, MGI_R(0.25));
    assert_int_equal(s.flags, 0);
    assert_int_equal(mgi_sensor_init(&s, 0, 1, 0, 1), MGI_CTRL_ARGUMENT_ERROR);
    assert_int_equal(mgi_sensor_init(&s, (mgi_real)NAN, 1, 0, 0), MGI_CTRL_NANINF);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hold_and_flags),
        cmocka_unit_test(test_stuck),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
