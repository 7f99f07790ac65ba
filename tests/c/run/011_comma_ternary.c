/* comma operator and nested ternary expressions, ternary as value and with side effects */
#include <stdio.h>

static int trace(int v)
{
    printf("[t%d]", v);
    return v;
}

static const char *classify(int n)
{
    return n < 0 ? "negative" : n == 0 ? "zero" : n < 10 ? "small" : n < 100 ? "medium" : "large";
}

int main(void)
{
    int a, b, c;
    int i;
    int vals[] = { -5, 0, 7, 42, 1000 };

    a = (b = 3, c = b * 2, c + 1);
    printf("a=%d b=%d c=%d\n", a, b, c);
    a = (trace(1), trace(2), trace(3));
    printf(" -> %d\n", a);
    for (i = 0; i < 5; i++)
        printf("%d is %s\n", vals[i], classify(vals[i]));
    for (i = 0; i < 6; i++) {
        int m = i % 3 == 0 ? (i % 2 == 0 ? 100 : 200) : (i % 2 == 0 ? 300 : 400);
        printf("i=%d m=%d\n", i, m);
    }
    b = 5;
    c = b > 3 ? trace(10) : trace(20);
    printf(" c=%d\n", c);
    c = b < 3 ? trace(10) : trace(20);
    printf(" c=%d\n", c);
    {
        int x = 1, y = 2;
        int big = x > y ? x : y;
        int small = (x < y) ? x : y;
        printf("big=%d small=%d\n", big, small);
        x = (y++, y++, y);
        printf("x=%d y=%d\n", x, y);
    }
    {
        int k, j;
        for (k = 0, j = 10; k < j; k += 3, j -= 2)
            printf("(%d,%d) ", k, j);
        printf("\n");
    }
    return 0;
}
