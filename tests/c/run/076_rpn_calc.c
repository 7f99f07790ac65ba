/* a reverse-polish calculator over space-separated tokens, numbers parsed with atoi */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static long stack[32];
static int sp;

static long pop(void) { return sp > 0 ? stack[--sp] : 0; }
static void push(long v) { stack[sp++] = v; }

static long eval(const char *expr)
{
    char buf[128];
    char *tok;
    char *end;
    strcpy(buf, expr);
    sp = 0;
    tok = buf;
    while (*tok) {
        long a, b;
        while (*tok == ' ')
            tok++;
        if (!*tok)
            break;
        end = tok;
        while (*end && *end != ' ')
            end++;
        if (*end)
            *end++ = '\0';
        if ((tok[0] >= '0' && tok[0] <= '9') || (tok[0] == '-' && tok[1] != '\0')) {
            push(atoi(tok));
        } else {
            b = pop();
            a = pop();
            switch (tok[0]) {
            case '+': push(a + b); break;
            case '-': push(a - b); break;
            case '*': push(a * b); break;
            case '/': push(b ? a / b : 0); break;
            case '%': push(b ? a % b : 0); break;
            default: printf("bad token %s\n", tok); push(0);
            }
        }
        tok = end;
    }
    return pop();
}

int main(void)
{
    const char *progs[] = { "3 4 +", "5 1 2 + 4 * + 3 -", "2 3 4 * +", "-7 2 /", "-7 2 %",
                            "100 7 % 3 *", "12 -5 *", "1 2 3 4 5 + + + +", "9 x" };
    int i;
    long total = 0;
    for (i = 0; i < 9; i++) {
        long r = eval(progs[i]);
        printf("%-20s = %ld\n", progs[i], r);
        total += r;
    }
    printf("total %ld\n", total);
    return 0;
}
