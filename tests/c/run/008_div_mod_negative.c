/* division and remainder with negative operands (truncation toward zero) */
#include <stdio.h>

int main(void)
{
    int a[] = { 7, -7, 7, -7, 0, 13, -13, 1 };
    int b[] = { 2, 2, -2, -2, 5, 4, 4, -1 };
    int i;
    long la = -100000000000L;
    for (i = 0; i < 8; i++) {
        int q = a[i] / b[i];
        int r = a[i] % b[i];
        printf("%d / %d = %d, %d %% %d = %d, check %d\n",
               a[i], b[i], q, a[i], b[i], r, q * b[i] + r == a[i]);
    }
    printf("long: %ld %ld\n", la / 7, la % 7);
    printf("long: %ld %ld\n", la / -7, la % -7);
    printf("unsigned: %u %u\n", 4000000000u / 7u, 4000000000u % 7u);
    {
        int x = -17;
        x /= 5;
        printf("x /= 5 -> %d\n", x);
        x = -17;
        x %= 5;
        printf("x %%= 5 -> %d\n", x);
    }
    {
        /* floor division built from truncating division */
        int n;
        for (n = -6; n <= 6; n += 3) {
            int q = n / 4;
            if ((n % 4 != 0) && (n < 0))
                q = q - 1;
            int m = n % 4;
            if (m < 0)
                m += 4;
            printf("floor(%d/4)=%d mod=%d\n", n, q, m);
        }
    }
    printf("-1 / 2 = %d, -1 %% 2 = %d\n", -1 / 2, -1 % 2);
    printf("(-9) / 3 = %d, 9 %% -4 = %d\n", (-9) / 3, 9 % -4);
    return 0;
}
