/* if/else chains and dangling else binding to the nearest if */
#include <stdio.h>

static const char *grade(int score)
{
    if (score >= 90)
        return "A";
    else if (score >= 80)
        return "B";
    else if (score >= 70)
        return "C";
    else if (score >= 60)
        return "D";
    else
        return "F";
}

static int dangling(int a, int b)
{
    int r = 0;
    if (a > 0)
        if (b > 0)
            r = 1;
        else
            r = 2;
    return r;
}

int main(void)
{
    int scores[] = { 95, 85, 75, 65, 55, 90, 60, 0 };
    int i;
    for (i = 0; i < 8; i++)
        printf("%d -> %s\n", scores[i], grade(scores[i]));
    printf("dangling: %d %d %d %d\n", dangling(1, 1), dangling(1, -1), dangling(-1, 1), dangling(-1, -1));
    for (i = -2; i <= 2; i++) {
        if (i < 0) {
            printf("%d neg", i);
            if (i == -2)
                printf(" (-2)");
        } else if (i == 0) {
            printf("%d zero", i);
        } else {
            if (i & 1)
                printf("%d odd", i);
            else
                printf("%d even", i);
        }
        printf("\n");
    }
    {
        int x = 3;
        if (x)
            if (x > 5)
                printf("big\n");
            else if (x > 2)
                printf("medium\n");
            else
                printf("small\n");
        if (!x) printf("zero\n"); else printf("nonzero\n");
    }
    return 0;
}
