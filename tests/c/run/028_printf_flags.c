/* printf flags - + 0 space #, widths and precisions like %5.2f and %-10s| */
#include <stdio.h>

int main(void)
{
    int vals[] = { 0, 7, -7, 1234, -98765 };
    double dv[] = { 0.0, 3.14159, -2.4, 1234.5678, -0.001 };
    const char *names[] = { "a", "bb", "cccc", "dddddddd", "eeeeeeeeeeee" };
    int i;

    for (i = 0; i < 5; i++)
        printf("|%d|%6d|%-6d|%+d|% d|%06d|%+06d|%-+6d|\n",
               vals[i], vals[i], vals[i], vals[i], vals[i], vals[i], vals[i], vals[i]);
    for (i = 0; i < 5; i++)
        printf("|%5.2f|%-9.3f|%+.1f|% .2f|%09.3f|%.0f|\n",
               dv[i], dv[i], dv[i], dv[i], dv[i], dv[i]);
    for (i = 0; i < 5; i++)
        printf("%-10s|%10s|%.2s|\n", names[i], names[i], names[i]);
    printf("|%#x|%#X|%#o|%#08x|%x|\n", 255, 255, 8, 255, 0);
    printf("|%#o|%#x|\n", 0, 0);
    printf("|%#.3g|%#g|%g|\n", 1.0, 2.5, 2.5);
    printf("|%-8x|%08X|%8o|\n", 48879, 48879, 511);
    printf("|%+e|% e|%-14e|%014e|\n", 12345.678, 12345.678, -0.5, 0.25);
    printf("|%+g|%-10g|%010g|\n", 0.0001, 1e20, -3.5);
    printf("|%5u|%-5u|%05u|\n", 42u, 42u, 42u);
    printf("|%+5ld|%-12lu|%012ld|\n", 123L, 456UL, -789L);
    printf("|%3s|%-3s|\n", "toolong", "x");
    printf("|%5c|%-5c|\n", 'Q', 'R');
    printf("|%5s|%%|\n", "%");
    {
        char table[3][12] = { "apples", "kiwi", "watermelon" };
        int qty[3] = { 12, 3, 150 };
        double price[3] = { 0.5, 0.25, 3.75 };
        for (i = 0; i < 3; i++)
            printf("%-12s %4d x %6.2f = %8.2f\n", table[i], qty[i], price[i], qty[i] * price[i]);
    }
    return 0;
}
