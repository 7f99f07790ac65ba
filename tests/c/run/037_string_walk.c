/* strings walked by pointer: length, copy, count, upper-case, find word starts */
#include <stdio.h>

static int my_strlen(const char *s)
{
    const char *p = s;
    while (*p)
        p++;
    return (int)(p - s);
}

static void my_strcpy(char *dst, const char *src)
{
    while ((*dst++ = *src++) != '\0')
        ;
}

static int count_char(const char *s, char c)
{
    int n = 0;
    for (; *s; s++)
        if (*s == c)
            n++;
    return n;
}

static void upcase(char *s)
{
    for (; *s != '\0'; ++s)
        if (*s >= 'a' && *s <= 'z')
            *s = (char)(*s - 'a' + 'A');
}

static int my_strcmp(const char *a, const char *b)
{
    while (*a && *a == *b) {
        a++;
        b++;
    }
    return (unsigned char)*a - (unsigned char)*b;
}

int main(void)
{
    const char *text = "the quick brown fox jumps over the lazy dog";
    char copy[64];
    const char *p;
    int words = 0;
    int in_word = 0;

    printf("len = %d\n", my_strlen(text));
    my_strcpy(copy, text);
    upcase(copy);
    printf("upper = %s\n", copy);
    printf("count 'o' = %d, count 'e' = %d\n", count_char(text, 'o'), count_char(text, 'e'));
    for (p = text; *p; p++) {
        if (*p != ' ' && !in_word) {
            words++;
            printf("word %d starts at %d with '%c'\n", words, (int)(p - text), *p);
        }
        in_word = *p != ' ';
    }
    printf("words = %d\n", words);
    printf("cmp: %d %d %d\n", my_strcmp("abc", "abc"), my_strcmp("abc", "abd") < 0, my_strcmp("b", "a") > 0);
    {
        const char *q = text + my_strlen(text);
        int n = 0;
        while (q > text && *(q - 1) != ' ') {
            q--;
            n++;
        }
        printf("last word '%s' has %d letters\n", q, n);
    }
    return 0;
}
