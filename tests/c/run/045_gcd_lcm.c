/* gcd (iterative and recursive), lcm, extended Euclid and coprime counting */
#include <stdio.h>

static unsigned gcd(unsigned a, unsigned b)
{
    while (b != 0) {
        unsigned t = a % b;
        a = b;
        b = t;
    }
    return a;
}

static long gcd_rec(long a, long b)
{
    return b == 0 ? a : gcd_rec(b, a % b);
}

static unsigned long lcm(unsigned long a, unsigned long b)
{
    return a / gcd((unsigned)a, (unsigned)b) * b;
}

static long ext_gcd(long a, long b, long *x, long *y)
{
    long g, x1, y1;
    if (b == 0) {
        *x = 1;
        *y = 0;
        return a;
    }
    g = ext_gcd(b, a % b, &x1, &y1);
    *x = y1;
    *y = x1 - (a / b) * y1;
    return g;
}

int main(void)
{
    unsigned pairs[][2] = { { 12, 18 }, { 17, 5 }, { 100, 75 }, { 0, 9 }, { 270, 192 }, { 1071, 462 } };
    int i;
    unsigned long l = 1;
    int coprime = 0;
    for (i = 0; i < 6; i++)
        printf("gcd(%u, %u) = %u, rec = %ld\n", pairs[i][0], pairs[i][1],
               gcd(pairs[i][0], pairs[i][1]), gcd_rec((long)pairs[i][0], (long)pairs[i][1]));
    for (i = 1; i <= 20; i++)
        l = lcm(l, (unsigned long)i);
    printf("lcm(1..20) = %lu\n", l);
    printf("lcm(21, 6) = %lu\n", lcm(21, 6));
    {
        long a = 240, b = 46, x, y;
        long g = ext_gcd(a, b, &x, &y);
        printf("ext_gcd(%ld, %ld) = %ld, x = %ld, y = %ld, check = %ld\n", a, b, g, x, y, a * x + b * y);
    }
    for (i = 1; i <= 36; i++)
        if (gcd((unsigned)i, 36u) == 1)
            coprime++;
    printf("phi(36) = %d\n", coprime);
    return 0;
}
