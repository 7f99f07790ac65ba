/* for, while and do-while with break and continue, and a nested loop left early. */
#include <stdio.h>

int main(void)
{
    int i, j;
    int sum = 0;
    int found = 0;

    for (i = 0; i < 20; i++) {
        if (i % 3 == 0)
            continue;
        if (i > 14)
            break;
        sum += i;
    }
    i = 0;
    while (i < 20) {
        i++;
        if (i % 4 != 0)
            continue;
        sum += i;
    }
    i = 0;
    do {
        i++;
        if (i == 2)
            continue;
        sum += i * 10;
    } while (i < 5);
    for (i = 1; i < 10 && !found; i++) {
        for (j = 1; j < 10; j++) {
            if (i * j == 42) {
                found = 1;
                break;
            }
        }
    }
    printf("sum=%d found=%d i=%d j=%d\n", sum, found, i, j);
    return 0;
}
