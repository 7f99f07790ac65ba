/* string and char literal escapes: \n \t \\ \" \' \0 \x41 \101, and their byte values */
#include <stdio.h>
#include <string.h>

int main(void)
{
    const char *s = "tab\there \"quoted\" back\\slash it's";
    char embedded[] = "ab\0cd";
    char hex[] = "\x41\x42\x43";
    char oct[] = "\101\102\103\60\7";
    char chars[] = { '\n', '\t', '\\', '\'', '"', '\0', '\x7f', '\101', 'a' };
    int i;

    printf("%s\n", s);
    printf("strlen(s) = %d\n", (int)strlen(s));
    printf("sizeof embedded = %d, strlen = %d, after nul: %s\n",
           (int)sizeof embedded, (int)strlen(embedded), embedded + 3);
    printf("hex = %s, oct prefix = %.4s\n", hex, oct);
    for (i = 0; i < (int)sizeof oct; i++)
        printf("%d ", oct[i]);
    printf("\n");
    for (i = 0; i < (int)sizeof chars; i++)
        printf("chars[%d] = %d\n", i, chars[i]);
    printf("single quote: %c, double quote: %c, backslash: %c\n", '\'', '"', '\\');
    printf("line1\nline2\n\tindented\n");
    printf("percent %% and quote \" inside printf\n");
    puts("puts with \"escapes\"\tand tab");
    printf("'A' == '\\x41': %d, 'A' == '\\101': %d, 'A' == 65: %d\n",
           'A' == '\x41', 'A' == '\101', 'A' == 65);
    printf("'0' + 5 = %c, 'a' - 'A' = %d\n", '0' + 5, 'a' - 'A');
    {
        const char *joined = "con" "cat" "enated";
        printf("%s (%d)\n", joined, (int)strlen(joined));
    }
    {
        char buf[] = "x\ty\n";
        int tabs = 0, newlines = 0;
        for (i = 0; buf[i] != '\0'; i++) {
            if (buf[i] == '\t')
                tabs++;
            if (buf[i] == '\n')
                newlines++;
        }
        printf("tabs=%d newlines=%d\n", tabs, newlines);
    }
    return 0;
}
