/* char arithmetic: caesar cipher, case conversion, digit parsing, signed char values */
#include <stdio.h>

static char rot(char c, int k)
{
    if (c >= 'a' && c <= 'z')
        return (char)('a' + (c - 'a' + k) % 26);
    if (c >= 'A' && c <= 'Z')
        return (char)('A' + (c - 'A' + k) % 26);
    return c;
}

static int parse_int(const char *s)
{
    int sign = 1, v = 0;
    if (*s == '-') {
        sign = -1;
        s++;
    }
    while (*s >= '0' && *s <= '9')
        v = v * 10 + (*s++ - '0');
    return sign * v;
}

int main(void)
{
    char msg[] = "Hello, World! xyz";
    char c;
    int i;
    signed char sc;
    unsigned char hi;

    for (i = 0; msg[i]; i++)
        msg[i] = rot(msg[i], 13);
    printf("rot13: %s\n", msg);
    for (i = 0; msg[i]; i++)
        msg[i] = rot(msg[i], 13);
    printf("back: %s\n", msg);
    for (c = 'a'; c <= 'f'; c++)
        printf("%c%c%d ", c, c - 32, c);
    printf("\n");
    printf("parse: %d %d %d\n", parse_int("12345"), parse_int("-678"), parse_int("9x9"));
    sc = -128;
    hi = 128;
    printf("sc=%d hi=%u sc==hi? %d (char)hi=%d\n", sc, hi, sc == hi, (char)hi);
    c = 'A';
    c = c + 'B' - 'A' + 1;
    printf("c = %c (%d)\n", c, c);
    c = '9';
    printf("'9' - '0' = %d, '9' + 1 = %d\n", c - '0', c + 1);
    {
        char s[] = "MiXeD CaSe 123";
        int up = 0, low = 0;
        for (i = 0; s[i]; i++) {
            if (s[i] >= 'A' && s[i] <= 'Z') {
                s[i] += 'a' - 'A';
                up++;
            } else if (s[i] >= 'a' && s[i] <= 'z') {
                s[i] -= 'a' - 'A';
                low++;
            }
        }
        printf("swapped case: %s (up %d low %d)\n", s, up, low);
    }
    {
        char big = 120;
        big += 10;
        printf("char 120 + 10 wraps to %d\n", big);
    }
    return 0;
}
