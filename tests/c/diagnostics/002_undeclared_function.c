/* error: call to undeclared function 'compute' (no prototype or definition in scope) */
#include <stdio.h>

int main(void)
{
    int r;
    r = compute(3);
    printf("%d\n", r);
    return 0;
}
