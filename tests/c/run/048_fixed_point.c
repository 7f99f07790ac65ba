/* fixed-point arithmetic in 16.16 format: mul, div, sqrt by iteration, printing */
#include <stdio.h>

typedef int fixed;

#define FRAC_BITS 16
#define ONE (1 << FRAC_BITS)
#define TO_FIXED(i) ((fixed)((i) * ONE))

static fixed fx_mul(fixed a, fixed b)
{
    return (fixed)(((long long)a * b) / ONE);
}

static fixed fx_div(fixed a, fixed b)
{
    return (fixed)(((long long)a * ONE) / b);
}

static void fx_print(const char *label, fixed v)
{
    int neg = v < 0;
    unsigned mag = neg ? (unsigned)(-(long long)v) : (unsigned)v;
    unsigned ip = mag >> FRAC_BITS;
    unsigned frac = (unsigned)(((unsigned long long)(mag & (ONE - 1)) * 10000u) >> FRAC_BITS);
    printf("%s = %s%u.%04u (raw %d)\n", label, neg ? "-" : "", ip, frac, v);
}

static fixed fx_sqrt(fixed x)
{
    fixed g = x > ONE ? x / 2 : ONE;
    int i;
    for (i = 0; i < 20; i++)
        g = (g + fx_div(x, g)) / 2;
    return g;
}

int main(void)
{
    fixed a = TO_FIXED(3) + ONE / 4;    /* 3.25 */
    fixed b = -TO_FIXED(1) - ONE / 2;   /* -1.5 */
    fixed c;
    int i;
    fx_print("a", a);
    fx_print("b", b);
    fx_print("a+b", a + b);
    fx_print("a-b", a - b);
    fx_print("a*b", fx_mul(a, b));
    fx_print("a/b", fx_div(a, b));
    fx_print("sqrt(2)", fx_sqrt(TO_FIXED(2)));
    fx_print("sqrt(a)", fx_sqrt(a));
    c = ONE;
    for (i = 0; i < 8; i++) {
        c = fx_mul(c, ONE + ONE / 10);
    }
    fx_print("1.1^8", c);
    printf("as double: %.4f\n", (double)c / ONE);
    return 0;
}
