/* unsupported feature (valid C, rejected by cesc): a union type */
#include <stdio.h>

union number {
    int i;
    float f;
};

int main(void)
{
    union number n;
    n.i = 42;
    printf("%d\n", n.i);
    return 0;
}
