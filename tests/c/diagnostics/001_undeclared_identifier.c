/* error: use of undeclared identifier 'count' */
#include <stdio.h>

int main(void)
{
    int total = 0;
    total = total +
        count;
    printf("%d\n", total);
    return 0;
}
