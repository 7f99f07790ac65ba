/* error: #include of a header file that does not exist */
#include <stdio.h>
#include "include/no_such_header_anywhere.h"

int main(void)
{
    printf("unreachable\n");
    return 0;
}
