/* pointer arithmetic: p + n, p - q, p++, comparisons, walking arrays by pointer */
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
    int data[8] = { 3, 1, 4, 1, 5, 9, 2, 6 };
    int *p = data;
    int *q = data + 7;
    int *mid;
    int x = 10, y = 20;
    int **pp;

    printf("*p=%d *q=%d q-p=%d\n", *p, *q, (int)(q - p));
    printf("*(p+3)=%d p[5]=%d 2[p]=%d\n", *(p + 3), p[5], 2[p]);
    mid = p + (q - p) / 2;
    printf("mid index %d value %d\n", (int)(mid - data), *mid);
    printf("p<q %d p>q %d p==data %d q!=p %d p<=mid %d q>=mid %d\n",
           p < q, p > q, p == data, q != p, p <= mid, q >= mid);
    printf("sum all %d, first half %d\n", sum_range(data, data + 8), sum_range(data, mid));
    while (p < q) {
        swap(p, q);
        p++;
        q--;
    }
    for (p = data; p != data + 8; p++)
        printf("%d ", *p);
    printf("\n");
    swap(&x, &y);
    printf("x=%d y=%d\n", x, y);
    p = &x;
    pp = &p;
    **pp = 99;
    printf("x=%d via pp\n", x);
    *pp = &y;
    *p += 1;
    printf("y=%d via p after retarget\n", y);
    {
        char s[] = "pointer";
        char *c = s + 7;
        while (c > s) {
            c--;
            putchar(*c);
        }
        putchar('\n');
    }
    {
        int grid[3][4] = { { 1, 2, 3, 4 }, { 5, 6, 7, 8 }, { 9, 10, 11, 12 } };
        int *flat = &grid[0][0];
        int (*row)[4] = grid;
        int k;
        int total = 0;
        for (k = 0; k < 12; k++)
            total += flat[k] * k;
        printf("weighted %d, row[2][1]=%d, (*(row+1))[3]=%d\n", total, row[2][1], (*(row + 1))[3]);
    }
    {
        const char *words[] = { "alpha", "beta", "gamma" };
        const char **w = words;
        printf("%s %c %s\n", *w, *(w[1] + 2), w[2] + 1);
    }
    return 0;
}
