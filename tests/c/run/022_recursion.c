/* recursion: factorial, fibonacci, small ackermann, power, digit sum */
#include <stdio.h>

static unsigned long long factorial(int n)
{
    if (n <= 1)
        return 1;
    return (unsigned long long)n * factorial(n - 1);
}

static int fib(int n)
{
    return n < 2 ? n : fib(n - 1) + fib(n - 2);
}

static int ackermann(int m, int n)
{
    if (m == 0)
        return n + 1;
    if (n == 0)
        return ackermann(m - 1, 1);
    return ackermann(m - 1, ackermann(m, n - 1));
}

static long power(long base, int exp)
{
    long half;
    if (exp == 0)
        return 1;
    half = power(base, exp / 2);
    if (exp % 2)
        return half * half * base;
    return half * half;
}

static int digit_sum(int n)
{
    if (n < 10)
        return n;
    return n % 10 + digit_sum(n / 10);
}

int main(void)
{
    int i;
    for (i = 0; i <= 20; i += 4)
        printf("%d! = %llu\n", i, factorial(i));
    for (i = 0; i < 15; i++)
        printf("%d ", fib(i));
    printf("\n");
    printf("fib(24) = %d\n", fib(24));
    for (i = 0; i <= 3; i++)
        printf("ack(%d,3) = %d\n", i, ackermann(i, 3));
    printf("ack(2,2) = %d\n", ackermann(2, 2));
    printf("3^13 = %ld, 2^40 = %ld\n", power(3, 13), power(2, 40));
    printf("digit_sum(987654321) = %d\n", digit_sum(987654321));
    return 0;
}
