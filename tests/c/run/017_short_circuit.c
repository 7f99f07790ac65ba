/* && and || short-circuit: side effects of the right operand are skipped */
#include <stdio.h>

static int calls = 0;

static int check(int id, int result)
{
    calls++;
    printf("check(%d)=%d ", id, result);
    return result;
}

int main(void)
{
    int r;
    int n = 0;
    int *null_ptr = NULL;
    int value = 7;
    int *ptr = &value;

    r = check(1, 0) && check(2, 1);
    printf("-> %d calls=%d\n", r, calls);
    r = check(3, 1) && check(4, 1);
    printf("-> %d calls=%d\n", r, calls);
    r = check(5, 1) || check(6, 0);
    printf("-> %d calls=%d\n", r, calls);
    r = check(7, 0) || check(8, 0);
    printf("-> %d calls=%d\n", r, calls);
    r = check(9, 0) || (check(10, 1) && check(11, 0)) || check(12, 5);
    printf("-> %d calls=%d\n", r, calls);

    if (null_ptr != NULL && *null_ptr > 0)
        printf("never\n");
    else
        printf("null guarded\n");
    if (ptr != NULL && *ptr > 0)
        printf("ptr value %d\n", *ptr);

    r = (n++ > 0) && (n++ > 0);
    printf("r=%d n=%d\n", r, n);
    r = (n++ > 0) || (n++ > 0);
    printf("r=%d n=%d\n", r, n);
    r = (n++ < 0) || (n++ > 0);
    printf("r=%d n=%d\n", r, n);
    {
        int i;
        int hits = 0;
        for (i = 0; i < 10; i++) {
            if (i % 2 == 0 || ++hits > 100)
                continue;
        }
        printf("hits=%d\n", hits);
    }
    printf("values: %d %d %d %d\n", 5 && 3, 0 || -2, !!9, !0 && !0);
    return calls;
}
