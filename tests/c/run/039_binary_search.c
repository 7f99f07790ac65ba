/* binary search over a sorted array: found indices, insertion points, probe counts */
#include <stdio.h>

static int probes;

static int bsearch_int(const int *a, int n, int key)
{
    int lo = 0, hi = n - 1;
    probes = 0;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        probes++;
        if (a[mid] == key)
            return mid;
        if (a[mid] < key)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -(lo + 1);
}

static int lower_bound(const int *a, int n, int key)
{
    int lo = 0, hi = n;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (a[mid] < key)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

int main(void)
{
    int a[32];
    int keys[] = { 0, 3, 4, 45, 93, 94, 100, -7, 50 };
    int i;
    int dup[] = { 1, 2, 2, 2, 3, 5, 5, 8 };
    for (i = 0; i < 32; i++)
        a[i] = i * 3;
    for (i = 0; i < (int)(sizeof keys / sizeof keys[0]); i++) {
        int r = bsearch_int(a, 32, keys[i]);
        if (r >= 0)
            printf("key %d found at %d after %d probes\n", keys[i], r, probes);
        else
            printf("key %d missing, insert at %d, %d probes\n", keys[i], -r - 1, probes);
    }
    for (i = 0; i <= 9; i++)
        printf("lower_bound(%d) = %d\n", i, lower_bound(dup, 8, i));
    return 0;
}
