/* printf conversions with widths, precision and flags, and the other output functions. */
#include <stdio.h>

int main(void)
{
    char buf[32];
    int n = snprintf(buf, sizeof buf, "%05d|%-4s|", 42, "ab");

    printf("[%d] [%5d] [%-5d] [%+d] [%x] [%#o] [%X]\n", -7, 42, 42, 42, 255, 8, 48879);
    printf("[%ld] [%lu] [%lld] [%hhd]\n", -1234567890123L, 4000000000UL, 1LL << 40, 300);
    printf("[%.2f] [%8.3f] [%e] [%g]\n", 3.14159, -2.5, 12345.678, 0.0001);
    printf("[%c] [%s] [%.3s] [%10s] [%%]\n", 'A', "text", "abcdef", "right");
    printf("%s (%d chars)\n", buf, n);
    puts("puts adds a newline");
    putchar('!');
    putchar('\n');
    return 0;
}
