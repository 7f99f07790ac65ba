/* while, do-while (runs at least once), for with empty parts and comma in header */
#include <stdio.h>

int main(void)
{
    int i, j;
    int n = 0;
    int total;

    i = 10;
    while (i > 0) {
        printf("%d ", i);
        i -= 3;
    }
    printf("| i=%d\n", i);

    i = 100;
    do {
        printf("do-while body i=%d\n", i);
        i++;
    } while (i < 50);

    i = 0;
    do
        n += i;
    while (++i < 5);
    printf("n=%d i=%d\n", n, i);

    for (i = 0, j = 10; i < j; i++, j--)
        printf("[%d %d]", i, j);
    printf("\n");

    i = 0;
    for (;;) {
        if (i * i > 50)
            break;
        i++;
    }
    printf("first i with i*i>50: %d\n", i);

    i = 3;
    for (; i < 6;)
        printf("i=%d ", i++);
    printf("\n");

    total = 0;
    for (i = 1; i <= 4; i++)
        for (j = 1; j <= i; j++)
            total += i * j;
    printf("total=%d\n", total);

    for (i = 0; i < 3; i++) {
        j = 0;
        while (j < i) {
            printf("(%d,%d)", i, j);
            j++;
        }
    }
    printf("\n");
    {
        unsigned k = 5;
        while (k--)
            printf("%u ", k);
        printf("k=%u\n", k);
    }
    return 0;
}
