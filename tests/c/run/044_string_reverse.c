/* string reverse in place, word-order reverse, palindromes */
#include <stdio.h>
#include <string.h>

static void reverse_range(char *lo, char *hi)
{
    while (lo < hi) {
        char t = *lo;
        *lo++ = *hi;
        *hi-- = t;
    }
}

static void reverse(char *s)
{
    int n = (int)strlen(s);
    if (n > 1)
        reverse_range(s, s + n - 1);
}

static void reverse_words(char *s)
{
    char *start = s;
    char *p;
    reverse(s);
    for (p = s;; p++) {
        if (*p == ' ' || *p == '\0') {
            if (p > start)
                reverse_range(start, p - 1);
            if (*p == '\0')
                break;
            start = p + 1;
        }
    }
}

static int is_palindrome(const char *s)
{
    const char *e = s + strlen(s);
    while (s < e) {
        e--;
        if (*s != *e)
            return 0;
        s++;
    }
    return 1;
}

int main(void)
{
    char a[] = "Hello, World";
    char b[] = "x";
    char c[] = "";
    char sentence[] = "one two three four";
    const char *cands[] = { "racecar", "abba", "abca", "a", "", "noon", "nope" };
    int i;
    int pals = 0;

    reverse(a);
    reverse(b);
    reverse(c);
    printf("[%s] [%s] [%s]\n", a, b, c);
    reverse(a);
    printf("back: %s\n", a);
    reverse_words(sentence);
    printf("words reversed: %s\n", sentence);
    for (i = 0; i < 7; i++) {
        int p = is_palindrome(cands[i]);
        pals += p;
        printf("\"%s\" palindrome: %d\n", cands[i], p);
    }
    return pals;
}
