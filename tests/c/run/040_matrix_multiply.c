/* matrix multiply of fixed-size int and double matrices, identity check, power */
#include <stdio.h>

#define DIM 3

static void mul(int a[DIM][DIM], int b[DIM][DIM], int out[DIM][DIM])
{
    int i, j, k;
    for (i = 0; i < DIM; i++)
        for (j = 0; j < DIM; j++) {
            int s = 0;
            for (k = 0; k < DIM; k++)
                s += a[i][k] * b[k][j];
            out[i][j] = s;
        }
}

static void copy(int dst[DIM][DIM], int src[DIM][DIM])
{
    int i, j;
    for (i = 0; i < DIM; i++)
        for (j = 0; j < DIM; j++)
            dst[i][j] = src[i][j];
}

static void print(const char *name, int m[DIM][DIM])
{
    int i, j;
    printf("%s =\n", name);
    for (i = 0; i < DIM; i++) {
        for (j = 0; j < DIM; j++)
            printf(" %6d", m[i][j]);
        printf("\n");
    }
}

int main(void)
{
    int a[DIM][DIM] = { { 1, 2, 3 }, { 4, 5, 6 }, { 7, 8, 9 } };
    int b[DIM][DIM] = { { 9, 8, 7 }, { 6, 5, 4 }, { 3, 2, 1 } };
    int id[DIM][DIM] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    int c[DIM][DIM], p[DIM][DIM], t[DIM][DIM];
    double r[2][3] = { { 0.5, 1.5, -2.0 }, { 1.0, 0.0, 0.25 } };
    double s[3][2] = { { 2.0, 1.0 }, { 4.0, -1.0 }, { 0.5, 8.0 } };
    int i, j, k, n;

    mul(a, b, c);
    print("a*b", c);
    mul(b, a, c);
    print("b*a", c);
    mul(a, id, c);
    print("a*id", c);
    copy(p, id);
    for (n = 1; n <= 4; n++) {
        mul(p, a, t);
        copy(p, t);
    }
    print("a^4", p);
    for (i = 0; i < 2; i++) {
        for (j = 0; j < 2; j++) {
            double acc = 0.0;
            for (k = 0; k < 3; k++)
                acc += r[i][k] * s[k][j];
            printf(" %8.3f", acc);
        }
        printf("\n");
    }
    return 0;
}
