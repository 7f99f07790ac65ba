/* sieve of Eratosthenes: primes below 200, prime counts, twin primes, goldbach pairs */
#include <stdio.h>
#include <string.h>

#define LIMIT 1000

static char composite[LIMIT + 1];

static void sieve(void)
{
    int i, j;
    memset(composite, 0, sizeof composite);
    composite[0] = composite[1] = 1;
    for (i = 2; i * i <= LIMIT; i++)
        if (!composite[i])
            for (j = i * i; j <= LIMIT; j += i)
                composite[j] = 1;
}

int main(void)
{
    int i, count = 0, twins = 0;
    int n;
    sieve();
    for (i = 2; i < 200; i++)
        if (!composite[i]) {
            printf("%d ", i);
            count++;
        }
    printf("\n%d primes below 200\n", count);
    for (n = 10; n <= LIMIT; n *= 10) {
        int c = 0;
        for (i = 2; i <= n; i++)
            c += !composite[i];
        printf("pi(%d) = %d\n", n, c);
    }
    for (i = 3; i + 2 <= LIMIT; i += 2)
        if (!composite[i] && !composite[i + 2])
            twins++;
    printf("twin prime pairs up to %d: %d\n", LIMIT, twins);
    for (n = 4; n <= 30; n += 2) {
        for (i = 2; i <= n / 2; i++)
            if (!composite[i] && !composite[n - i])
                break;
        printf("%d = %d + %d\n", n, i, n - i);
    }
    return count == 46 ? 0 : 1;
}
