/* malloc, calloc and free of arrays and structs; calloc memory is zeroed */
#include <stdio.h>
#include <stdlib.h>

struct item {
    int id;
    double weight;
    char code[4];
};

int main(void)
{
    int n = 10;
    int i;
    int *squares = malloc(n * sizeof(int));
    long *zeros = calloc(8, sizeof(long));
    struct item *items;
    struct item *single;
    double total = 0.0;

    if (squares == NULL || zeros == NULL)
        return 1;
    for (i = 0; i < n; i++)
        squares[i] = i * i;
    for (i = 0; i < n; i++)
        printf("%d ", squares[i]);
    printf("\n");
    for (i = 0; i < 8; i++)
        printf("%ld", zeros[i]);
    printf(" (calloc zeros)\n");

    items = calloc(5, sizeof(struct item));
    if (items == NULL)
        return 1;
    for (i = 0; i < 5; i++) {
        items[i].id = 100 + i;
        items[i].weight = 1.25 * (i + 1);
        items[i].code[0] = (char)('A' + i);
        items[i].code[1] = (char)('a' + i);
    }
    for (i = 0; i < 5; i++) {
        printf("item %d %.2f %s\n", items[i].id, items[i].weight, items[i].code);
        total += items[i].weight;
    }
    printf("total weight %.2f\n", total);

    single = malloc(sizeof *single);
    if (single == NULL)
        return 1;
    *single = items[2];
    single->id = -1;
    printf("single %d %.2f %s, original %d\n", single->id, single->weight, single->code, items[2].id);

    {
        int *grow = malloc(2 * sizeof(int));
        int cap = 2, len = 0;
        for (i = 0; i < 9; i++) {
            if (len == cap) {
                int *bigger = malloc(2 * cap * sizeof(int));
                int k;
                for (k = 0; k < len; k++)
                    bigger[k] = grow[k];
                free(grow);
                grow = bigger;
                cap *= 2;
            }
            grow[len++] = i * 3;
        }
        printf("grown len %d cap %d last %d\n", len, cap, grow[len - 1]);
        free(grow);
    }
    free(single);
    free(items);
    free(zeros);
    free(squares);
    return 0;
}
