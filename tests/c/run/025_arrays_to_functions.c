/* arrays passed to functions as int a[] and int *a; callee modifications are visible */
#include <stdio.h>

static int sum(int a[], int n)
{
    int i, s = 0;
    for (i = 0; i < n; i++)
        s += a[i];
    return s;
}

static void scale(int *a, int n, int k)
{
    int i;
    for (i = 0; i < n; i++)
        a[i] *= k;
}

static int max_index(const int a[], int n)
{
    int i, best = 0;
    for (i = 1; i < n; i++)
        if (a[i] > a[best])
            best = i;
    return best;
}

static void fill(char *buf, int n, char c)
{
    int i;
    for (i = 0; i < n - 1; i++)
        buf[i] = (char)(c + i);
    buf[n - 1] = '\0';
}

static void reverse(int *a, int n)
{
    int *lo = a, *hi = a + n - 1;
    while (lo < hi) {
        int t = *lo;
        *lo++ = *hi;
        *hi-- = t;
    }
}

static void print(const char *label, int *a, int n)
{
    int i;
    printf("%s:", label);
    for (i = 0; i < n; i++)
        printf(" %d", a[i]);
    printf("\n");
}

int main(void)
{
    int v[6] = { 4, 8, 15, 16, 23, 42 };
    char letters[7];
    printf("sum = %d\n", sum(v, 6));
    printf("sum of tail = %d\n", sum(v + 2, 4));
    scale(v, 3, -2);
    print("scaled", v, 6);
    printf("max at %d\n", max_index(v, 6));
    reverse(v, 6);
    print("reversed", v, 6);
    reverse(&v[1], 4);
    print("middle reversed", v, 6);
    fill(letters, 7, 'k');
    printf("letters = %s\n", letters);
    return 0;
}
