/* shifts within width on unsigned and non-negative signed values, bitwise & | ^ ~ */
#include <stdio.h>

int main(void)
{
    unsigned u = 0x80000001u;
    int s = 0x12345678;
    unsigned long long big = 1ULL;
    int i;
    unsigned char uc = 0xA5;

    printf("u << 1 = %#x\n", u << 1);
    printf("u >> 1 = %#x\n", u >> 1);
    printf("u >> 31 = %u\n", u >> 31);
    printf("s >> 4 = %#x\n", s >> 4);
    printf("s << 2 = %#x\n", s << 2);
    printf("1 << 30 = %d\n", 1 << 30);
    for (i = 0; i < 64; i += 9) {
        printf("1ULL << %d = %llu\n", i, big << i);
    }
    printf("~0u = %u\n", ~0u);
    printf("~5 = %d\n", ~5);
    printf("0xF0 & 0x3C = %#x\n", 0xF0 & 0x3C);
    printf("0xF0 | 0x3C = %#x\n", 0xF0 | 0x3C);
    printf("0xF0 ^ 0x3C = %#x\n", 0xF0 ^ 0x3C);
    printf("uc = %u, ~uc & 0xFF = %u, uc >> 2 = %u\n", uc, ~uc & 0xFF, uc >> 2);
    {
        unsigned x = 0xDEADBEEFu;
        int count = 0;
        unsigned rot;
        unsigned t = x;
        while (t) {
            count += t & 1u;
            t >>= 1;
        }
        printf("popcount(%#x) = %d\n", x, count);
        rot = (x << 8) | (x >> 24);
        printf("rotl8 = %#x\n", rot);
        printf("low byte %#x, high byte %#x\n", x & 0xFFu, (x >> 24) & 0xFFu);
        printf("swap halves %#x\n", ((x & 0xFFFFu) << 16) | (x >> 16));
    }
    {
        long v = 1000000L;
        printf("v << 20 = %ld\n", v << 20);
        printf("v >> 3 = %ld\n", v >> 3);
    }
    {
        unsigned flags = 0;
        flags |= 1u << 3;
        flags |= 1u << 7;
        flags &= ~(1u << 3);
        flags ^= 0x11u;
        printf("flags = %#x, bit7 = %u\n", flags, (flags >> 7) & 1u);
    }
    return 0;
}
