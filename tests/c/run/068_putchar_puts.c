/* output with putchar and puts only: drawing shapes, puts adds a newline */
#include <stdio.h>

static void line(char c, int n)
{
    int i;
    for (i = 0; i < n; i++)
        putchar(c);
    putchar('\n');
}

static void print_uint(unsigned n)
{
    if (n >= 10)
        print_uint(n / 10);
    putchar('0' + (int)(n % 10));
}

int main(void)
{
    int i, j;
    int r;
    puts("triangle:");
    for (i = 1; i <= 5; i++)
        line('*', i);
    puts("diamond:");
    for (i = -3; i <= 3; i++) {
        int a = i < 0 ? -i : i;
        for (j = 0; j < a; j++)
            putchar(' ');
        for (j = 0; j < 2 * (3 - a) + 1; j++)
            putchar(j % 2 ? '-' : '#');
        putchar('\n');
    }
    puts("");
    puts("numbers:");
    for (i = 0; i < 5; i++) {
        print_uint((unsigned)(i * 12345));
        putchar(i < 4 ? ',' : '\n');
    }
    r = putchar('X');
    putchar('\n');
    print_uint((unsigned)r);
    putchar('\n');
    r = puts("puts returns non-negative");
    puts(r >= 0 ? "ok" : "bad");
    return 0;
}
