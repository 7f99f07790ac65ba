/* a local header included twice (include guard), its macros, typedef and helper function */
#include <stdio.h>
#include "include/util.h"
#include "include/util.h"
#include "include/config.h"

static Point add_points(Point a, Point b)
{
    Point r;
    r.x = a.x + b.x;
    r.y = a.y + b.y;
    return r;
}

int main(void)
{
    int data[] = { 5, -3, 12, 8, -7, 1 };
    Point p = { 3, 4 };
    Point q = { -1, 10 };
    Point s;
    int i;

    printf("util version %d, config level %d, big %d, name %s\n", UTIL_VERSION, LEVEL, BIG_LEVEL, NAME);
    printf("ARRAY_LEN(data) = %d\n", ARRAY_LEN(data));
    printf("util_sum = %d\n", util_sum(data, ARRAY_LEN(data)));
    printf("util_sum of first 3 = %d\n", util_sum(data, 3));
    for (i = 0; i < ARRAY_LEN(data); i++)
        printf("%d: sq=%d clamp=%d max0=%d\n", data[i], SQUARE(data[i]), CLAMP(data[i], -5, 6), MAX(data[i], 0));
    s = add_points(p, q);
    printf("sum point (%d, %d), dist2 %d\n", s.x, s.y, SQUARE(s.x) + SQUARE(s.y));
    printf("ABS_DIFF(p.x, q.y) = %d, MIN = %d\n", ABS_DIFF(p.x, q.y), MIN(p.x, q.y));
#ifdef FEATURE_A
    printf("FEATURE_A on\n");
#endif
#if LEVEL > 3 && !defined(FEATURE_B)
    printf("level > 3 without feature B\n");
#endif
#undef SQUARE
#define SQUARE(x) ((x) * (x) * 1000)
    printf("redefined SQUARE(3) = %d\n", SQUARE(3));
#if defined FEATURE_B
    printf("feature B\n");
#elif defined FEATURE_A && LEVEL == 4
    printf("elif: feature A at level 4\n");
#else
    printf("neither\n");
#endif
    return 0;
}
