/* switch with fallthrough, a default in the middle, grouped labels and break. */
#include <stdio.h>

static int score(int n)
{
    int s = 0;
    switch (n) {
    case 0:
        s += 1;
    case 1:
        s += 10;
        break;
    default:
        s = -1;
    case 5:
        s += 1000;
        break;
    case 6:
    case 7:
        s = 7777;
    }
    return s;
}

static const char *kind(char c)
{
    switch (c) {
    case 'a': case 'e': case 'i': case 'o': case 'u':
        return "vowel";
    default:
        return "other";
    }
}

int main(void)
{
    int n;
    for (n = -1; n <= 7; n++)
        printf("score(%d) = %d\n", n, score(n));
    printf("%s %s\n", kind('e'), kind('x'));
    return 0;
}
