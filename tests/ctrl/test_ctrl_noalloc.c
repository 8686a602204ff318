/* The controller step allocates nothing: an allocation interposer counts
 * every malloc/calloc/realloc/free in the process around 200 000 steps of
 * a controller with every feature on (pair magnets with exact inversion,
 * PD + integral + feedforward + payload feedback, shaping, limits, faults).
 * Plain builds define malloc & co. here (forwarding to glibc's __libc_*);
 * under AddressSanitizer, which owns malloc, its allocation hooks count. */
#include "ctrl_test.h"

#include "mgiso/ctrl_axis.h"

static volatile int armed;
static volatile long n_calls;

#if defined(__SANITIZE_ADDRESS__)
int __sanitizer_install_malloc_and_free_hooks(void (*m)(const volatile void *, size_t),
                                               void (*f)(const volatile void *));
static void on_malloc(const volatile void *p, size_t n)
{
    (void)p;
    (void)n;
    if (armed)
        n_calls++;
}
static void on_free(const volatile void *p)
{
    if (armed && p)
        n_calls++;
}
static void install(void)
{
    __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}
#else
void *__libc_malloc(size_t n);
void *__libc_calloc(size_t n, size_t size);
void *__libc_realloc(void *p, size_t n);
void __libc_free(void *p);

static void count(void)
{
    if (armed)
        n_calls++;
}
void *malloc(size_t n)
{
    count();
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t size)
{
    count();
    return __libc_calloc(n, size);
}
void *realloc(void *p, size_t n)
{
    count();
    return __libc_realloc(p, n);
}
void free(void *p)
{
    if (p)
        count();
    __libc_free(p);
}
static void install(void)
{
}
#endif

static mgi_axis_ctrl_params everything(void)
{
    mgi_axis_ctrl_params p;
    mgi_axis_ctrl_default(&p);
    p.gap_nominal_m = MGI_R(0.003);
    p.gap_sign = MGI_R(-1.0);
    p.gap_min_m = MGI_R(0.0);
    p.gap_max_m = MGI_R(0.01);
    p.accel_max_mps2 = MGI_R(100.0);
    p.stuck_samples = 100;
    assert_int_equal(mgi_axis_gains_modal(10, 2, MGI_R(0.7), MGI_R(0.2), &p.law.gains),
                     MGI_CTRL_OK);
    p.law.gains.gv_ns_per_m = 5;
    p.law.gains.ga_ns2_per_m = MGI_R(0.5);
    p.law.dcblock_hz = MGI_R(0.005);
    p.law.force_min_n = -200;
    p.law.force_max_n = 200;
    p.law.integral_max_n = 50;
    p.law.n_shaping = 2;
    assert_int_equal(mgi_biquad_notch(120, 3, p.fs_hz, &p.law.shaping[0]), MGI_CTRL_OK);
    assert_int_equal(mgi_biquad_lowpass(800, MGI_R(0.7), p.fs_hz, &p.law.shaping[1]),
                     MGI_CTRL_OK);
    p.act.kind = MGI_ACT_MAGNET_PAIR;
    p.act.kappa_n_m2_per_a2 = MGI_R(2.8e-4);
    p.act.bias_current_a = 2;
    p.act.gap0_m = MGI_R(0.003);
    p.act.min_gap_m = MGI_R(0.0005);
    p.act.current_max_a = 6;
    p.act.slew_a_per_s = 2000;
    return p;
}

/* The interposer itself must see an allocation, or the test proves nothing. */
static void test_interposer_counts(void **st)
{
    (void)st;
    install();
    void *(*volatile alloc)(size_t) = malloc;
    void (*volatile release)(void *) = free;
    n_calls = 0;
    armed = 1;
    void *q = alloc(32);
    release(q);
    armed = 0;
    assert_int_equal(n_calls, 2);
}

static void test_step_does_not_allocate(void **st)
{
    (void)st;
    install();
    mgi_axis_ctrl_params p = everything();
    mgi_axis_ctrl c;
    assert_int_equal(mgi_axis_ctrl_init(&c, &p), MGI_CTRL_OK);
    mgi_axis_ctrl_out o;
    double sum = 0.0;
    n_calls = 0;
    armed = 1;
    for (long n = 0; n < 200000; n++) {
        double t = (double)n / 5000.0;
        mgi_axis_ctrl_in in = { (mgi_real)(0.003 + 2e-4 * sin(7.0 * t)),
                                (mgi_real)(0.3 * sin(40.0 * t)), (mgi_real)(0.1 * cos(3.0 * t)) };
        if (n % 9973 == 0)
            in.gap_m = (mgi_real)NAN;
        if (n % 7919 == 0)
            in.base_accel_mps2 = (mgi_real)INFINITY;
        mgi_axis_ctrl_step(&c, &in, &o);
        sum += (double)o.current_a[0] + (double)o.current_a[1];
    }
    mgi_axis_ctrl_reset(&c);
    armed = 0;
    assert_int_equal(n_calls, 0);
    assert_true(isfinite(sum));
    assert_true(c.steps == 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_interposer_counts),
        cmocka_unit_test(test_step_does_not_allocate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
