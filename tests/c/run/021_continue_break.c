/* continue in for, while and do-while; break out of nested loops via flags */
#include <stdio.h>

int main(void)
{
    int i, j;
    int sum = 0;

    for (i = 0; i < 20; i++) {
        if (i % 3 == 0)
            continue;
        if (i > 14)
            break;
        sum += i;
    }
    printf("for: sum=%d i=%d\n", sum, i);

    i = 0;
    sum = 0;
    while (i < 20) {
        i++;
        if (i % 4 != 0)
            continue;
        sum += i;
        if (sum > 30)
            break;
    }
    printf("while: sum=%d i=%d\n", sum, i);

    i = 0;
    sum = 0;
    do {
        i++;
        if (i == 2 || i == 5)
            continue;
        sum += i * 10;
    } while (i < 7);
    printf("do-while: sum=%d i=%d\n", sum, i);

    {
        int found = 0;
        for (i = 1; i < 10 && !found; i++) {
            for (j = 1; j < 10; j++) {
                if (i * j == 42) {
                    found = 1;
                    break;
                }
                if (j > i)
                    continue;
            }
        }
        printf("found=%d i=%d j=%d\n", found, i, j);
    }
    {
        int count = 0;
        for (i = 0; i < 5; i++) {
            j = 0;
            while (1) {
                j++;
                if (j > i)
                    break;
                if (j == 2)
                    continue;
                count++;
            }
        }
        printf("count=%d\n", count);
    }
    return 3;
}
