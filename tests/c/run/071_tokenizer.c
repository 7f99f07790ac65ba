/* split a line into fields with strchr, count words with a frequency table, format with snprintf */
#include <stdio.h>
#include <string.h>

#define MAXW 16

struct word {
    char text[12];
    int count;
};

static struct word table[MAXW];
static int nwords;

static void add_word(const char *begin, int len)
{
    int i;
    char tmp[12];
    if (len > 11)
        len = 11;
    memcpy(tmp, begin, (size_t)len);
    tmp[len] = '\0';
    for (i = 0; i < nwords; i++)
        if (strcmp(table[i].text, tmp) == 0) {
            table[i].count++;
            return;
        }
    strcpy(table[nwords].text, tmp);
    table[nwords].count = 1;
    nwords++;
}

int main(void)
{
    const char *csv = "name,age,city\tx,\"quoted\",'single',\\back";
    const char *p = csv;
    const char *comma;
    const char *text = "the cat and the dog and the bird";
    char out[32];
    int field = 0;
    int i, n;

    while ((comma = strchr(p, ',')) != NULL) {
        printf("field %i: %.*s\n", field++, (int)(comma - p), p);
        p = comma + 1;
    }
    printf("field %i: %s\n", field, p);
    printf("tab at %d, \\x41\\102 = %s\n", (int)(strchr(csv, '\t') - csv), "\x41\102");
    p = text;
    while (*p) {
        const char *sp = strchr(p, ' ');
        int len = sp ? (int)(sp - p) : (int)strlen(p);
        add_word(p, len);
        p += len;
        if (*p == ' ')
            p++;
    }
    for (i = 0; i < nwords; i++) {
        n = snprintf(out, sizeof out, "%-6s|%3i|%s", table[i].text, table[i].count,
                     table[i].count > 1 ? "repeated" : "once");
        printf("%s (%d chars)\n", out, n);
    }
    n = snprintf(out, 10, "%s", "0123456789abcdef");
    printf("truncated \"%s\", would need %d, nul at %d: %d\n", out, n, 9, out[9] == '\0');
    printf("quote chars: %c %c %c, nul char value %d\n", '\'', '"', '\\', '\0');
    return 0;
}
