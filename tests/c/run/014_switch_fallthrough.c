/* switch with fallthrough, default in the middle, break, and cases on chars */
#include <stdio.h>

static int score(int n)
{
    int s = 0;
    switch (n) {
    case 0:
        s += 1;
    case 1:
        s += 10;
    case 2:
        s += 100;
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
    case ' ':
        return "space";
    default:
        if (c >= '0' && c <= '9')
            return "digit";
        return "other";
    }
}

int main(void)
{
    int n;
    const char *text = "hi 42 you";
    const char *p;
    for (n = -1; n <= 8; n++)
        printf("score(%d) = %d\n", n, score(n));
    for (p = text; *p; p++)
        printf("'%c' %s\n", *p, kind(*p));
    {
        int days = 0;
        int month;
        for (month = 1; month <= 12; month++) {
            switch (month) {
            case 2:
                days += 28;
                break;
            case 4: case 6: case 9: case 11:
                days += 30;
                break;
            default:
                days += 31;
            }
        }
        printf("days in year: %d\n", days);
    }
    return 0;
}
