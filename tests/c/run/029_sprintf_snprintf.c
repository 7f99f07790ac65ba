/* sprintf and snprintf into buffers (including truncation), then printed */
#include <stdio.h>
#include <string.h>

int main(void)
{
    char buf[64];
    char small[8];
    int n;
    int i;
    char line[128];
    int pos = 0;

    n = sprintf(buf, "%d-%s-%c", 42, "abc", 'z');
    printf("sprintf wrote %d: %s\n", n, buf);
    n = sprintf(buf, "%08.3f|%x", 3.14159, 48879);
    printf("sprintf wrote %d: %s\n", n, buf);
    n = snprintf(small, sizeof small, "%s", "truncate me");
    printf("snprintf returned %d, got \"%s\" (len %d)\n", n, small, (int)strlen(small));
    n = snprintf(small, sizeof small, "%d", 1234);
    printf("snprintf returned %d, got \"%s\"\n", n, small);
    n = snprintf(small, 1, "xyz");
    printf("snprintf size 1 returned %d, empty=%d\n", n, small[0] == '\0');
    for (i = 0; i < 5; i++)
        pos += sprintf(line + pos, "%d^2=%d; ", i, i * i);
    printf("%s(len %d)\n", line, pos);
    pos = 0;
    for (i = 0; i < 20; i++) {
        int w = snprintf(line + pos, sizeof line - pos, "[%d]", i * 7);
        if (w >= (int)(sizeof line - pos))
            break;
        pos += w;
    }
    printf("%s\n", line);
    {
        char name[32];
        char full[64];
        sprintf(name, "%s_%03d", "item", 7);
        sprintf(full, "%-10s|%5.1f%%", name, 99.5);
        printf("%s\n", full);
        printf("len(full) = %d\n", (int)strlen(full));
    }
    {
        char hex[17];
        unsigned long v = 0xCAFEBABEUL;
        int k;
        for (k = 0; k < 8; k++)
            sprintf(hex + 2 * k, "%02lx", (v >> (56 - 8 * k)) & 0xFFUL);
        printf("hex = %s\n", hex);
    }
    return 0;
}
