/* unsigned overflow wrap-around, unary minus on unsigned, modular hashing */
#include <stdio.h>

int main(void)
{
    unsigned u = 4294967295u;
    unsigned short us = 65535;
    unsigned char uc = 255;
    unsigned long ul = 18446744073709551615UL;
    unsigned long long ull = 0;
    unsigned h = 2166136261u;
    const char *s = "wrap-around";
    int i;

    printf("u + 1 = %u\n", u + 1);
    printf("u * 2 = %u\n", u * 2);
    printf("0u - 1 = %u\n", 0u - 1);
    printf("-1u = %u, -u = %u, -(5u) = %u\n", -1u, -u, -(5u));
    printf("-ul = %lu, ul + 2 = %lu\n", -ul, ul + 2);
    us++;
    uc += 2;
    ull--;
    printf("us=%u uc=%u ull=%llu\n", us, uc, ull);
    for (; *s; s++) {
        h ^= (unsigned char)*s;
        h *= 16777619u;
    }
    printf("fnv1a = %u (%08x)\n", h, h);
    {
        unsigned x = 1;
        for (i = 0; i < 40; i++)
            x *= 3;
        printf("3^40 mod 2^32 = %u\n", x);
    }
    {
        unsigned long long lcg = 12345;
        for (i = 0; i < 5; i++) {
            lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
            printf("lcg %llu top %llu\n", lcg, lcg >> 60);
        }
    }
    {
        unsigned a = 10, b = 20;
        unsigned diff = a - b;
        int sdiff = (int)(a - b);
        printf("a - b = %u, as int %d, b - a = %u\n", diff, sdiff, b - a);
        printf("a - b > a: %d\n", a - b > a);
    }
    {
        unsigned char c = 0;
        int n = 0;
        do {
            c += 51;
            n++;
        } while (c != 0);
        printf("uchar += 51 returns to 0 after %d steps\n", n);
    }
    return 0;
}
