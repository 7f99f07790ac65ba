/* shared helpers for the cesc corpus: macros, a typedef and a plain helper function */
#ifndef CES_UTIL_H
#define CES_UTIL_H

#define UTIL_VERSION 3
#define ARRAY_LEN(a) ((int)(sizeof(a) / sizeof((a)[0])))
#define SQUARE(x) ((x) * (x))
#define MAX(a, b) ((a) > (b) ? (a) : (b))
#define MIN(a, b) ((a) < (b) ? (a) : (b))
#define CLAMP(x, lo, hi) (MIN(MAX((x), (lo)), (hi)))
#define ABS_DIFF(a, b) ((a) > (b) ? (a) - (b) : (b) - (a))

typedef struct {
    int x;
    int y;
} Point;

int util_sum(const int *a, int n)
{
    int s = 0;
    int i;
    for (i = 0; i < n; i++)
        s += a[i];
    return s;
}

#endif
