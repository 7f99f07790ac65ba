/* order of side effects in a && b, a || b, a ? b : c and the comma operator */
#include <stdio.h>

static int log_pos = 0;
static int log_buf[64];

static int note(int v)
{
    log_buf[log_pos++] = v;
    return v;
}

static void dump(const char *label)
{
    int i;
    printf("%s:", label);
    for (i = 0; i < log_pos; i++)
        printf(" %d", log_buf[i]);
    printf("\n");
    log_pos = 0;
}

int main(void)
{
    int r;
    int x = 0;

    r = note(1) && note(2) && note(3);
    dump("and");
    r = note(0) && note(4);
    dump("and-short");
    r = note(0) || note(5) || note(6);
    dump("or");
    r = note(1) ? note(7) : note(8);
    dump("ternary-true");
    r = note(0) ? note(7) : note(8);
    dump("ternary-false");
    r = (note(9), note(10), note(11));
    dump("comma");
    printf("r=%d\n", r);
    r = note(2) > note(1) ? (note(3), note(4)) : note(5);
    dump("mixed");
    r = (x = note(20)) && (x += note(1));
    dump("assign-and");
    printf("x=%d r=%d\n", x, r);
    x = 0;
    r = x++ || x++ || x++;
    printf("x=%d r=%d\n", x, r);
    x = 5;
    r = (x-- > 5) ? x * 100 : x * 10;
    printf("x=%d r=%d\n", x, r);
    x = 1;
    r = (x++, x++, x * 10);
    printf("x=%d r=%d\n", x, r);
    {
        int a = 0, b = 0;
        int i;
        for (i = 0; i < 4; i++) {
            if ((a++ < 2) && (b++ < 1))
                printf("i=%d both ", i);
            else
                printf("i=%d not ", i);
        }
        printf("\na=%d b=%d\n", a, b);
    }
    return 0;
}
