/* rand and srand: glibc's deterministic sequence after srand(7) and srand(1) */
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    int i;
    int hist[10] = { 0 };
    int a[5], b[5];

    srand(7);
    for (i = 0; i < 10; i++)
        printf("%d ", rand() % 100);
    printf("\n");

    srand(1);
    for (i = 0; i < 5; i++)
        a[i] = rand();
    srand(1);
    for (i = 0; i < 5; i++)
        b[i] = rand();
    for (i = 0; i < 5; i++)
        printf("%d %s\n", a[i], a[i] == b[i] ? "same" : "different");

    srand(42);
    for (i = 0; i < 1000; i++)
        hist[rand() % 10]++;
    for (i = 0; i < 10; i++)
        printf("bucket %d: %d\n", i, hist[i]);
    {
        /* shuffle a deck of 10 with Fisher-Yates */
        int deck[10];
        srand(2024);
        for (i = 0; i < 10; i++)
            deck[i] = i;
        for (i = 9; i > 0; i--) {
            int j = rand() % (i + 1);
            int t = deck[i];
            deck[i] = deck[j];
            deck[j] = t;
        }
        for (i = 0; i < 10; i++)
            printf("%d ", deck[i]);
        printf("\n");
    }
    printf("RAND_MAX = %d\n", RAND_MAX);
    return 0;
}
