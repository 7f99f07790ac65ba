/* const variables and parameters, enums with explicit and implicit values used in switch */
#include <stdio.h>

enum color { RED, GREEN = 5, BLUE, YELLOW = 10, CYAN = YELLOW + 2, MAGENTA };
enum weekday { MON = 1, TUE, WED, THU, FRI, SAT, SUN };
enum { FLAG_A = 1, FLAG_B = 2, FLAG_C = 4, FLAG_ALL = FLAG_A | FLAG_B | FLAG_C };

static const int table[] = { 1, 1, 2, 6, 24, 120 };
static const double scale = 2.5;

static const char *color_name(enum color c)
{
    switch (c) {
    case RED: return "red";
    case GREEN: return "green";
    case BLUE: return "blue";
    case YELLOW: return "yellow";
    case CYAN: return "cyan";
    case MAGENTA: return "magenta";
    }
    return "unknown";
}

static int is_weekend(enum weekday d)
{
    switch (d) {
    case SAT:
    case SUN:
        return 1;
    default:
        return 0;
    }
}

static int sum_const(const int *a, const int n)
{
    int i, s = 0;
    for (i = 0; i < n; i++)
        s += a[i];
    return s;
}

int main(void)
{
    enum color cs[] = { RED, GREEN, BLUE, YELLOW, CYAN, MAGENTA };
    enum weekday d;
    const int limit = 6;
    int i;
    unsigned flags = FLAG_A | FLAG_C;
    for (i = 0; i < 6; i++)
        printf("%s = %d\n", color_name(cs[i]), (int)cs[i]);
    for (d = MON; d <= SUN; d++)
        printf("day %d weekend %d\n", (int)d, is_weekend(d));
    printf("sum of table = %d, scaled = %.2f\n", sum_const(table, limit), sum_const(table, limit) * scale);
    printf("FLAG_ALL = %d, flags has B: %d, has C: %d\n", FLAG_ALL, (flags & FLAG_B) != 0, (flags & FLAG_C) != 0);
    {
        enum color c = BLUE;
        int n = c + 1;
        c = (enum color)(c + 4);
        printf("n = %d, c = %s, sizeof(enum color) = %d\n", n, color_name(c), (int)sizeof(enum color));
    }
    return MAGENTA;
}
