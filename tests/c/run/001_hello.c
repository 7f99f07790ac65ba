/* hello world: printf, puts, putchar and int main(void) returning 0 */
#include <stdio.h>

int main(void)
{
    int i;
    printf("Hello, world!\n");
    puts("Hello from puts");
    for (i = 0; i < 5; i++) {
        putchar('a' + i);
    }
    putchar('\n');
    printf("%d + %d = %d\n", 2, 3, 2 + 3);
    printf("%s has %d letters\n", "cesc", 4);
    printf("done%c", '\n');
    {
        int total = 0;
        for (i = 1; i <= 10; i++)
            total += i;
        printf("sum 1..10 = %d\n", total);
    }
    return 0;
}
