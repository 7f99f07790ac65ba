/* every integer type: sizes, limits and arithmetic in each type */
#include <stdio.h>

int main(void)
{
    char c = 'A';
    signed char sc = -100;
    unsigned char uc = 200;
    short s = -12345;
    unsigned short us = 54321;
    int i = -2000000000;
    unsigned u = 4000000000u;
    long l = -9000000000000000000L;
    unsigned long ul = 18000000000000000000UL;
    long long ll = -1234567890123456789LL;
    unsigned long long ull = 12345678901234567890ULL;

    printf("sizes: %d %d %d %d %d %d %d %d %d %d %d\n",
           (int)sizeof(char), (int)sizeof(signed char), (int)sizeof(unsigned char),
           (int)sizeof(short), (int)sizeof(unsigned short), (int)sizeof(int),
           (int)sizeof(unsigned), (int)sizeof(long), (int)sizeof(unsigned long),
           (int)sizeof(long long), (int)sizeof(unsigned long long));
    printf("char %d %c\n", c, c);
    printf("signed char %d\n", sc);
    printf("unsigned char %u\n", uc);
    printf("short %d, unsigned short %u\n", s, us);
    printf("int %d, unsigned %u\n", i, u);
    printf("long %ld, unsigned long %lu\n", l, ul);
    printf("long long %lld, unsigned long long %llu\n", ll, ull);

    c = c + 2;
    sc = sc - 28;
    uc = uc + 55;
    s = s * 2;
    us = us / 7;
    i = i / 3;
    u = u % 1000003u;
    l = l / 1000;
    ul = ul >> 3;
    ll = ll * 7 / 9;
    ull = ull ^ 0xFFFFFFFFULL;
    printf("after: %c %d %u %d %u %d %u %ld %lu %lld %llu\n",
           c, sc, uc, s, us, i, u, l, ul, ll, ull);
    printf("max values: %d %u %ld %lu\n", 2147483647, 4294967295u,
           9223372036854775807L, 18446744073709551615UL);
    printf("min values: %d %ld\n", -2147483647 - 1, -9223372036854775807L - 1);
    return 0;
}
