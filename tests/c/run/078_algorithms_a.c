/* second takes on small algorithms: sort, search, sieve, reverse, gcd/lcm, isqrt, Collatz, Ackermann */
#include <stdio.h>
#include <string.h>

static int count_down(int n);
static int count_up(int n, int limit);

static int count_down(int n) { return n <= 0 ? 0 : 1 + count_up(n - 1, n); }
static int count_up(int n, int limit) { return n >= limit ? 0 : 2 + count_down(n - 1); }

static int ack(int m, int n)
{
    if (m == 0) return n + 1;
    if (n == 0) return ack(m - 1, 1);
    return ack(m - 1, ack(m, n - 1));
}

static unsigned gcd(unsigned a, unsigned b) { return b ? gcd(b, a % b) : a; }

static int isqrt(int n)
{
    int r = 0;
    while ((r + 1) * (r + 1) <= n)
        r++;
    return r;
}

static void sort(int *a, int n)
{
    int i, j;
    for (i = 0; i < n; i++)
        for (j = n - 1; j > i; j--)
            if (a[j - 1] > a[j]) {
                int t = a[j - 1];
                a[j - 1] = a[j];
                a[j] = t;
            }
}

static int search(const int a[], int n, int key)
{
    int lo = 0, hi = n;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (a[mid] == key) return mid;
        if (a[mid] < key) lo = mid + 1; else hi = mid;
    }
    return -1;
}

int main(void)
{
    int a[] = { 42, -1, 17, 8, 99, 0, 23, 8 };
    char prime[60];
    char s[] = "algorithms";
    int i, j, n;
    unsigned long x;

    sort(a, 8);
    for (i = 0; i < 8; i++)
        printf("%d ", a[i]);
    printf("| find 23 at %d, find 5 at %d\n", search(a, 8, 23), search(a, 8, 5));
    memset(prime, 1, sizeof prime);
    for (i = 2; i < 60; i++)
        for (j = i * i; prime[i] && j < 60; j += i)
            prime[j] = 0;
    for (i = 2, n = 0; i < 60; i++)
        if (prime[i]) n++;
    printf("primes below 60: %d\n", n);
    for (i = 0, j = (int)strlen(s) - 1; i < j; i++, j--) {
        char t = s[i];
        s[i] = s[j];
        s[j] = t;
    }
    printf("reversed: %s\n", s);
    printf("gcd(84,36)=%u lcm=%u isqrt(99)=%d isqrt(100)=%d\n", gcd(84, 36), 84 / gcd(84, 36) * 36, isqrt(99), isqrt(100));
    for (x = 6, n = 0; x != 1; n++)
        x = x % 2 ? 3 * x + 1 : x / 2;
    printf("collatz(6) = %d steps, ack(2,3) = %d, ack(3,2) = %d\n", n, ack(2, 3), ack(3, 2));
    printf("mutual: %d %d\n", count_down(5), count_up(2, 6));
    i = 0;
    n = 0;
    do {
        i++;
        if (i % 3 == 0)
            continue;
        n += i;
    } while (i < 10);
    printf("do-while with continue: n=%d i=%d\n", n, i);
    return 0;
}
