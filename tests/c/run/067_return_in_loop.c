/* return from inside loops: search, early exit from nested loops, while(1) with returns */
#include <stdio.h>

static int index_of(const int *a, int n, int key)
{
    int i;
    for (i = 0; i < n; i++)
        if (a[i] == key)
            return i;
    return -1;
}

static int find_pair(const int *a, int n, int target, int *pi, int *pj)
{
    int i, j;
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++)
            if (a[i] + a[j] == target) {
                *pi = i;
                *pj = j;
                return 1;
            }
    return 0;
}

static int first_power_above(int base, int limit)
{
    int v = 1;
    int steps = 0;
    while (1) {
        v *= base;
        steps++;
        if (v > limit)
            return steps;
    }
}

static int digits_until_zero(const char *s)
{
    int n = 0;
    do {
        if (*s == '0')
            return n;
        n++;
    } while (*++s);
    return -n;
}

int main(void)
{
    int a[] = { 8, 3, 11, 7, 2, 9, 4 };
    int i, j;
    printf("index_of 7 = %d, 5 = %d\n", index_of(a, 7, 7), index_of(a, 7, 5));
    if (find_pair(a, 7, 13, &i, &j))
        printf("pair for 13: a[%d]=%d + a[%d]=%d\n", i, a[i], j, a[j]);
    if (!find_pair(a, 7, 100, &i, &j))
        printf("no pair for 100\n");
    printf("first_power_above(3, 1000) = %d\n", first_power_above(3, 1000));
    printf("first_power_above(2, 1000000) = %d\n", first_power_above(2, 1000000));
    printf("digits_until_zero: %d %d\n", digits_until_zero("123056"), digits_until_zero("999"));
    return 0;
}
