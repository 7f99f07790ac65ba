/* a bitset over unsigned words; main(argc, argv); all compound assignment operators */
#include <stdio.h>
#include <string.h>

#define BITS 128
#define WORD_BITS 32
#define NWORDS (BITS / WORD_BITS)

typedef struct {
    unsigned w[NWORDS];
} bitset;

static void bs_set(bitset *b, int i) { b->w[i / WORD_BITS] |= 1u << (i % WORD_BITS); }
static void bs_clear(bitset *b, int i) { b->w[i / WORD_BITS] &= ~(1u << (i % WORD_BITS)); }
static void bs_flip(bitset *b, int i) { b->w[i / WORD_BITS] ^= 1u << (i % WORD_BITS); }
static int bs_test(const bitset *b, int i) { return (b->w[i / WORD_BITS] >> (i % WORD_BITS)) & 1u; }

static int bs_count(const bitset *b)
{
    int i, n = 0;
    for (i = 0; i < NWORDS; i++) {
        unsigned x = b->w[i];
        while (x) {
            x &= x - 1;
            n++;
        }
    }
    return n;
}

int main(int argc, char **argv)
{
    bitset a, b;
    int i;
    unsigned v = 1000;
    int k = 77;
    (void)argv;
    printf("argc=%d\n", argc);
    memset(&a, 0, sizeof a);
    for (i = 0; i < BITS; i += 3)
        bs_set(&a, i);
    memcpy(&b, &a, sizeof a);
    for (i = 0; i < BITS; i += 5)
        bs_flip(&b, i);
    bs_clear(&b, 0);
    printf("count a=%d b=%d test b[3]=%d b[5]=%d b[15]=%d\n", bs_count(&a), bs_count(&b),
           bs_test(&b, 3), bs_test(&b, 5), bs_test(&b, 15));
    for (i = 0; i < NWORDS; i++)
        printf("word %d: a=%08x b=%08x and=%08x\n", i, a.w[i], b.w[i], a.w[i] & b.w[i]);
    printf("-v = %u, ~v = %u, -v + v = %u\n", -v, ~v, -v + v);
    v += 5; v -= 1; v *= 7; v /= 3; v %= 1000;
    printf("v=%u\n", v);
    v <<= 8; v >>= 2; v |= 3; v &= 0x3FFu; v ^= 0x155u;
    printf("v=%#x\n", v);
    k += 3; k -= 10; k *= -2; k /= 4; k %= 9;
    printf("k=%d\n", k);
    k = 5; k <<= 4; k >>= 1; k |= 0x100; k &= 0x1F8; k ^= 0xF;
    printf("k=%d\n", k);
    return 0;
}
