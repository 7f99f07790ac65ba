/* 2-D and 3-D arrays with full and partial initializers, row pointers, sums */
#include <stdio.h>

static int cube[2][3][4] = {
    { { 1, 2, 3, 4 }, { 5, 6, 7, 8 }, { 9, 10, 11, 12 } },
    { { 13, 14 }, { 15 } }
};

int main(void)
{
    int m[3][4] = { { 1, 2, 3, 4 }, { 5, 6 }, { 7 } };
    int flat[2][3] = { 1, 2, 3, 4 };
    char words[3][5] = { "ab", "cdef" };
    double d[2][2] = { { 0.5 }, { 1.5, 2.5 } };
    int i, j, k;
    int total = 0;

    for (i = 0; i < 3; i++) {
        for (j = 0; j < 4; j++)
            printf("%3d", m[i][j]);
        printf("\n");
    }
    for (i = 0; i < 2; i++)
        for (j = 0; j < 3; j++)
            printf("flat[%d][%d]=%d%s", i, j, flat[i][j], j == 2 ? "\n" : " ");
    for (i = 0; i < 3; i++)
        printf("words[%d] = \"%s\" (first byte %d)\n", i, words[i], words[i][0]);
    printf("d: %.1f %.1f %.1f %.1f\n", d[0][0], d[0][1], d[1][0], d[1][1]);
    for (i = 0; i < 2; i++)
        for (j = 0; j < 3; j++)
            for (k = 0; k < 4; k++)
                total += cube[i][j][k] * (i + 1);
    printf("weighted cube total = %d\n", total);
    printf("cube[1][0][1]=%d cube[1][1][0]=%d cube[1][2][3]=%d\n", cube[1][0][1], cube[1][1][0], cube[1][2][3]);
    printf("sizeof cube=%d cube[0]=%d cube[0][0]=%d\n", (int)sizeof cube, (int)sizeof cube[0], (int)sizeof cube[0][0]);
    for (i = 0; i < 2; i++)
        for (j = 0; j < 3; j++)
            cube[i][j][3] = cube[i][j][0] + cube[i][j][1];
    for (j = 0; j < 3; j++)
        printf("row %d last: %d %d\n", j, cube[0][j][3], cube[1][j][3]);
    {
        int (*row)[4] = m;
        int *cell = m[1];
        row++;
        cell[3] = 66;
        printf("(*row)[1]=%d m[1][3]=%d\n", (*row)[1], m[1][3]);
    }
    {
        int tri[4][4];
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++)
                tri[i][j] = (j == 0 || j == i) ? 1 : (j < i ? tri[i - 1][j - 1] + tri[i - 1][j] : 0);
        for (i = 0; i < 4; i++)
            printf("%d %d %d %d\n", tri[i][0], tri[i][1], tri[i][2], tri[i][3]);
    }
    return 0;
}
