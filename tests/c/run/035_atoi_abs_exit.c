/* atoi and abs from stdlib; the program ends with exit(2) called from a helper */
#include <stdio.h>
#include <stdlib.h>

static void finish(int checksum)
{
    printf("finishing with checksum %d\n", checksum);
    exit(checksum % 7);
}

int main(void)
{
    const char *inputs[] = { "42", "-17", "  123", "+8", "0", "99abc", "2147483647", "-2147483647" };
    int i;
    int checksum = 0;
    for (i = 0; i < 8; i++) {
        int v = atoi(inputs[i]);
        printf("atoi(\"%s\") = %d, abs = %d\n", inputs[i], v, abs(v));
        checksum += abs(v) % 1000;
    }
    printf("abs(-0) = %d, abs(5) = %d, labs(-9L) = %ld\n", abs(-0), abs(5), labs(-9L));
    {
        int diffs[] = { 3, -10, 7, -2 };
        int total = 0;
        for (i = 0; i < 4; i++)
            total += abs(diffs[i] - 1);
        printf("total abs diff = %d\n", total);
        checksum += total;
    }
    finish(checksum);
    printf("not reached\n");
    return 0;
}
