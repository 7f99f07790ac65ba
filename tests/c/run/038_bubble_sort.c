/* bubble sort with swap counting and early exit, on ints and on strings */
#include <stdio.h>
#include <string.h>

static int bubble_sort(int *a, int n)
{
    int i, j, swaps = 0;
    for (i = 0; i < n - 1; i++) {
        int swapped = 0;
        for (j = 0; j < n - 1 - i; j++) {
            if (a[j] > a[j + 1]) {
                int t = a[j];
                a[j] = a[j + 1];
                a[j + 1] = t;
                swaps++;
                swapped = 1;
            }
        }
        if (!swapped)
            break;
    }
    return swaps;
}

static void sort_words(char w[][8], int n)
{
    int i, j;
    char tmp[8];
    for (i = 0; i < n; i++)
        for (j = 0; j + 1 < n - i; j++)
            if (strcmp(w[j], w[j + 1]) > 0) {
                strcpy(tmp, w[j]);
                strcpy(w[j], w[j + 1]);
                strcpy(w[j + 1], tmp);
            }
}

static void show(const int *a, int n)
{
    int i;
    for (i = 0; i < n; i++)
        printf("%d%c", a[i], i + 1 < n ? ' ' : '\n');
}

int main(void)
{
    int a[] = { 64, 34, 25, 12, 22, 11, 90, -5, 0, 34 };
    int sorted[] = { 1, 2, 3, 4, 5 };
    char words[5][8] = { "pear", "apple", "fig", "banana", "cherry" };
    int n = (int)(sizeof a / sizeof a[0]);
    int i;
    int swaps;

    show(a, n);
    swaps = bubble_sort(a, n);
    show(a, n);
    printf("swaps = %d\n", swaps);
    printf("swaps on sorted = %d\n", bubble_sort(sorted, 5));
    sort_words(words, 5);
    for (i = 0; i < 5; i++)
        printf("%s ", words[i]);
    printf("\n");
    return swaps == 30 ? 0 : 1;
}
