/* K&R style main() counting characters, words and lines of an embedded text */
#include <stdio.h>

#define IN 1
#define OUT 0

static const char *text = "Now is the time\nfor all good men\n\tto come to the aid\nof their party.\n";

main()
{
    int c, nl, nw, nc, state;
    int digits[10], i;
    int upper = 0;
    const char *p = text;

    state = OUT;
    nl = nw = nc = 0;
    for (i = 0; i < 10; ++i)
        digits[i] = 0;
    while ((c = *p++) != '\0') {
        ++nc;
        if (c == '\n')
            ++nl;
        if (c == ' ' || c == '\n' || c == '\t')
            state = OUT;
        else if (state == OUT) {
            state = IN;
            ++nw;
        }
        if (c >= 'a' && c <= 'z')
            ++digits[(c - 'a') % 10];
        if (c >= 'A' && c <= 'Z')
            ++upper;
    }
    printf("lines %d words %d chars %d upper %d\n", nl, nw, nc, upper);
    for (i = 0; i < 10; ++i)
        printf("bucket %d: %d\n", i, digits[i]);
    return nw;
}
