/* integer square root by Newton's method and by bit-by-bit, checked against squares */
#include <stdio.h>

static unsigned isqrt_newton(unsigned n)
{
    unsigned x, y;
    if (n < 2)
        return n;
    x = n / 2 + 1;
    y = (x + n / x) / 2;
    while (y < x) {
        x = y;
        y = (x + n / x) / 2;
    }
    return x;
}

static unsigned long long isqrt_bits(unsigned long long n)
{
    unsigned long long res = 0;
    unsigned long long bit = 1ULL << 62;
    while (bit > n)
        bit >>= 2;
    while (bit != 0) {
        if (n >= res + bit) {
            n -= res + bit;
            res = (res >> 1) + bit;
        } else {
            res >>= 1;
        }
        bit >>= 2;
    }
    return res;
}

int main(void)
{
    unsigned tests[] = { 0, 1, 2, 3, 4, 15, 16, 17, 99, 100, 1000000, 4294967295u };
    int i;
    int bad = 0;
    for (i = 0; i < 12; i++) {
        unsigned r = isqrt_newton(tests[i]);
        unsigned long long r2 = isqrt_bits(tests[i]);
        printf("isqrt(%u) = %u / %llu\n", tests[i], r, r2);
        if (r != r2)
            bad++;
    }
    printf("isqrt(10^18) = %llu\n", isqrt_bits(1000000000000000000ULL));
    printf("isqrt(2^64-1) = %llu\n", isqrt_bits(18446744073709551615ULL));
    for (i = 1; i < 2000; i += 37) {
        unsigned long long n = (unsigned long long)i * i;
        if (isqrt_bits(n) != (unsigned long long)i || isqrt_bits(n - 1) != (unsigned long long)(i - 1))
            bad++;
    }
    printf("mismatches: %d\n", bad);
    return bad;
}
