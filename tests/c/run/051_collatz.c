/* Collatz sequence lengths with a memo table, longest chain below a bound */
#include <stdio.h>

#define MEMO 10000

static int memo[MEMO];

static int collatz_len(unsigned long n)
{
    int steps = 0;
    unsigned long start = n;
    while (n != 1) {
        if (n < MEMO && memo[n] != 0) {
            steps += memo[n];
            break;
        }
        n = (n % 2 == 0) ? n / 2 : 3 * n + 1;
        steps++;
    }
    if (start < MEMO)
        memo[start] = steps;
    return steps;
}

int main(void)
{
    unsigned long n;
    int best = 0;
    unsigned long best_n = 1;
    unsigned long x = 27;
    int shown = 0;
    for (n = 1; n <= 10; n++)
        printf("len(%lu) = %d\n", n, collatz_len(n));
    for (n = 1; n < MEMO; n++) {
        int l = collatz_len(n);
        if (l > best) {
            best = l;
            best_n = n;
        }
    }
    printf("longest below %d: n=%lu len=%d\n", MEMO, best_n, best);
    printf("path of 27:");
    while (x != 1 && shown < 20) {
        printf(" %lu", x);
        x = x & 1 ? 3 * x + 1 : x >> 1;
        shown++;
    }
    printf(" ...\n");
    printf("len(837799) = %d\n", collatz_len(837799UL));
    return 0;
}
