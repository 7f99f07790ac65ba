/* 2-D arrays passed as int m[][4]: transpose, row sums, trace */
#include <stdio.h>

#define N 4

static void print_matrix(const char *label, int m[][4], int rows)
{
    int i, j;
    printf("%s:\n", label);
    for (i = 0; i < rows; i++) {
        for (j = 0; j < N; j++)
            printf("%4d", m[i][j]);
        printf("\n");
    }
}

static void transpose(int m[][4])
{
    int i, j;
    for (i = 0; i < N; i++)
        for (j = i + 1; j < N; j++) {
            int t = m[i][j];
            m[i][j] = m[j][i];
            m[j][i] = t;
        }
}

static int trace(int m[][4])
{
    int i, t = 0;
    for (i = 0; i < N; i++)
        t += m[i][i];
    return t;
}

static void row_sums(int m[][4], int rows, int out[])
{
    int i, j;
    for (i = 0; i < rows; i++) {
        out[i] = 0;
        for (j = 0; j < N; j++)
            out[i] += m[i][j];
    }
}

int main(void)
{
    int m[4][4];
    int wide[2][4] = { { 1, 1, 1, 1 }, { 2, 3, 5, 7 } };
    int sums[4];
    int i, j;
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++)
            m[i][j] = i * 10 + j;
    print_matrix("m", m, 4);
    printf("trace = %d\n", trace(m));
    transpose(m);
    print_matrix("transposed", m, 4);
    row_sums(m, 4, sums);
    for (i = 0; i < 4; i++)
        printf("row %d sum %d\n", i, sums[i]);
    row_sums(wide, 2, sums);
    printf("wide sums %d %d\n", sums[0], sums[1]);
    print_matrix("wide", wide, 2);
    return trace(m) % 7;
}
