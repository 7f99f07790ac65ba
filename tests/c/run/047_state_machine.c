/* a state machine with enum + switch: tokenize numbers, identifiers and operators */
#include <stdio.h>

enum state { START, IN_NUMBER, IN_IDENT, IN_SPACE };
enum kind { K_NUMBER = 1, K_IDENT, K_OP = 10 };

static int is_digit(char c) { return c >= '0' && c <= '9'; }
static int is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

static const char *state_name(enum state s)
{
    switch (s) {
    case START: return "START";
    case IN_NUMBER: return "NUMBER";
    case IN_IDENT: return "IDENT";
    case IN_SPACE: return "SPACE";
    }
    return "?";
}

static void emit(enum kind k, const char *begin, const char *end)
{
    printf("token kind=%d '%.*s'\n", (int)k, (int)(end - begin), begin);
}

int main(void)
{
    const char *src = "x1 = 42 + foo_bar*7  - 3;";
    const char *p = src;
    const char *tok = src;
    enum state st = START;
    int transitions = 0;
    for (;; p++) {
        char c = *p;
        enum state next;
        if (is_digit(c) && st == IN_IDENT)
            next = IN_IDENT;
        else if (is_digit(c))
            next = IN_NUMBER;
        else if (is_alpha(c))
            next = IN_IDENT;
        else if (c == ' ')
            next = IN_SPACE;
        else
            next = START;
        if (next != st || next == START) {
            switch (st) {
            case IN_NUMBER: emit(K_NUMBER, tok, p); break;
            case IN_IDENT: emit(K_IDENT, tok, p); break;
            default: break;
            }
            if (next != st) {
                transitions++;
                printf("  %s -> %s\n", state_name(st), state_name(next));
            }
            tok = p;
        }
        if (c == '\0')
            break;
        if (next == START)
            emit(K_OP, p, p + 1);
        st = next;
    }
    printf("transitions: %d\n", transitions);
    return 0;
}
