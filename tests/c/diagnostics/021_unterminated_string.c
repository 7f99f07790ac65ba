/* error: unterminated string literal (missing closing quote) */
#include <stdio.h>

int main(void)
{
    printf("hello
);
    return 0;
}
