/* Pointer arithmetic, comparison and difference, out-parameters and a pointer to a pointer. */
#include <stdio.h>

static int sum_range(const int *begin, const int *end)
{
    int s = 0;
    while (begin < end)
        s += *begin++;
    return s;
}

static void swap(int *a, int *b)
{
    int t = *a;
    *a = *b;
    *b = t;
}

int main(void)
{
    int data[6] = { 3, 1, 4, 1, 5, 9 };
    int *p = data;
    int *q = data + 5;
    int x = 10, y = 20;
    int *px = &x;
    int **pp = &px;
    char word[] = "pointer";
    char *c = word + 7;

    printf("sum %d, q-p=%d, p[2]=%d\n", sum_range(data, data + 6), (int)(q - p), p[2]);
    while (p < q)
        swap(p++, q--);
    swap(&x, &y);
    **pp = 99;
    printf("%d %d %d %d\n", data[0], data[5], x, y);
    while (c > word)
        putchar(*--c);
    putchar('\n');
    return 0;
}
