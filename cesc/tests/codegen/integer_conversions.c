/* Integer promotions, the usual arithmetic conversions, truncating casts and unsigned wrap. */
#include <stdio.h>

int main(void)
{
    unsigned char uc = 200;
    signed char sc = -100;
    short s = -30000;
    unsigned u = 1;
    long l = -1;
    double d = -3.7;
    int big = 1000;

    printf("%d %d\n", uc + uc, sc * 2);
    printf("%d\n", s - 10000);
    printf("%d %d\n", -1 < u, l < u);
    printf("%u %lu\n", u - 2, (unsigned long)l);
    printf("%d %d %d\n", (char)big, (unsigned char)big, (short)100000);
    printf("%d %ld\n", (int)d, (long)(d * 10.0));
    uc += 100;
    sc -= 100;
    printf("%u %d %u\n", uc, sc, 0xFFu << 28 >> 4);
    return 0;
}
