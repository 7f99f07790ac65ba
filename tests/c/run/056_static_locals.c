/* static locals keep their value across calls; static globals and functions */
#include <stdio.h>

static int total_calls;

static int next_id(void)
{
    static int id = 100;
    total_calls++;
    return id++;
}

static int running_sum(int x)
{
    static int sum;
    sum += x;
    return sum;
}

static const char *cycle(void)
{
    static const char *names[] = { "red", "green", "blue" };
    static int pos = 0;
    const char *r = names[pos];
    pos = (pos + 1) % 3;
    total_calls++;
    return r;
}

static int fib_next(void)
{
    static int a = 0, b = 1;
    int r = a;
    int t = a + b;
    a = b;
    b = t;
    return r;
}

int main(void)
{
    int i;
    for (i = 0; i < 4; i++)
        printf("id %d\n", next_id());
    for (i = 1; i <= 5; i++)
        printf("running_sum(%d) = %d\n", i, running_sum(i));
    for (i = 0; i < 7; i++)
        printf("%s ", cycle());
    printf("\n");
    for (i = 0; i < 12; i++)
        printf("%d ", fib_next());
    printf("\n");
    for (i = 0; i < 3; i++) {
        static int block_static = 5;
        int automatic = 5;
        block_static *= 2;
        automatic *= 2;
        printf("block_static=%d automatic=%d\n", block_static, automatic);
    }
    printf("total_calls=%d\n", total_calls);
    return 0;
}
