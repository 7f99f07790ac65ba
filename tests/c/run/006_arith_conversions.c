/* usual arithmetic conversions: int vs unsigned, long vs unsigned, mixed float */
#include <stdio.h>

int main(void)
{
    int neg = -1;
    unsigned one = 1u;
    long lneg = -1L;
    unsigned long ulone = 1UL;
    int r;

    printf("-1 < 1u: %d\n", -1 < 1u);
    printf("neg < one: %d\n", neg < one);
    printf("-1L < 1u: %d\n", -1L < 1u);
    printf("lneg < one: %d\n", lneg < one);
    printf("lneg < ulone: %d\n", lneg < ulone);
    printf("(unsigned)-1 = %u\n", (unsigned)neg);
    printf("neg + one = %u\n", neg + one);
    printf("lneg + one = %ld\n", lneg + one);
    printf("neg * 2u = %u\n", neg * 2u);
    printf("neg / 2u = %u\n", neg / 2u);
    printf("7 / 2 * 2.0 = %f\n", 7 / 2 * 2.0);
    printf("7 / 2.0 * 2 = %f\n", 7 / 2.0 * 2);
    printf("3u - 5 = %u\n", 3u - 5);
    printf("(long)(3u - 5) = %ld\n", (long)(3u - 5));
    printf("3L - 5u = %ld\n", 3L - 5u);
    printf("sizeof(1 + 1L) = %d, sizeof(1u + 1) = %d\n",
           (int)sizeof(1 + 1L), (int)sizeof(1u + 1));
    r = 0;
    if (neg > one)
        r += 1;
    if (lneg > (long)one)
        r += 2;
    if ((unsigned char)neg == 255)
        r += 4;
    if ((signed char)200 < 0)
        r += 8;
    printf("r = %d\n", r);
    {
        unsigned short us = 65535;
        int x = us * 2;
        printf("ushort*2 = %d\n", x);
        printf("ushort > -1: %d\n", us > -1);
    }
    {
        unsigned u = 10;
        long l = -20;
        printf("u + l = %ld\n", u + l);
    }
    return r;
}
