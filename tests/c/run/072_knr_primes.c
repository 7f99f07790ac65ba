/* K&R style main() (implicit int) printing primes by trial division and their gaps */
#include <stdio.h>

int is_prime(int n)
{
    int d;
    if (n < 2)
        return 0;
    for (d = 2; d * d <= n; d++)
        if (n % d == 0)
            return 0;
    return 1;
}

main()
{
    int n, count = 0, last = 0, max_gap = 0, gap_at = 0;
    for (n = 2; count < 30; n++) {
        if (!is_prime(n))
            continue;
        printf("%d%s", n, (count + 1) % 10 ? " " : "\n");
        if (last && n - last > max_gap) {
            max_gap = n - last;
            gap_at = last;
        }
        last = n;
        count++;
    }
    printf("max gap %d after %d\n", max_gap, gap_at);
    {
        int sum = 0;
        for (n = 0; n < 100; n++)
            if (is_prime(n))
                sum += n;
        printf("sum of primes below 100 = %d\n", sum);
    }
    return 0;
}
