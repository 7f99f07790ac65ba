/* mutual recursion with prototypes: is_even/is_odd and a recursive-descent expression parser */
#include <stdio.h>

int is_even(unsigned n);
int is_odd(unsigned n);
static int parse_expr(const char **s);
static int parse_term(const char **s);
static int parse_factor(const char **s);

int is_even(unsigned n)
{
    return n == 0 ? 1 : is_odd(n - 1);
}

int is_odd(unsigned n)
{
    return n == 0 ? 0 : is_even(n - 1);
}

static int parse_factor(const char **s)
{
    int v = 0;
    if (**s == '(') {
        (*s)++;
        v = parse_expr(s);
        (*s)++; /* skip ')' */
        return v;
    }
    if (**s == '-') {
        (*s)++;
        return -parse_factor(s);
    }
    while (**s >= '0' && **s <= '9') {
        v = v * 10 + (**s - '0');
        (*s)++;
    }
    return v;
}

static int parse_term(const char **s)
{
    int v = parse_factor(s);
    while (**s == '*' || **s == '/') {
        char op = **s;
        (*s)++;
        if (op == '*')
            v *= parse_factor(s);
        else
            v /= parse_factor(s);
    }
    return v;
}

static int parse_expr(const char **s)
{
    int v = parse_term(s);
    while (**s == '+' || **s == '-') {
        char op = **s;
        (*s)++;
        if (op == '+')
            v += parse_term(s);
        else
            v -= parse_term(s);
    }
    return v;
}

int main(void)
{
    const char *exprs[] = { "1+2*3", "(1+2)*3", "100/7-2", "-(4+5)*2", "2*(3+(4-1))*5", "42" };
    unsigned n;
    int i;
    for (n = 0; n < 8; n++)
        printf("%u even=%d odd=%d\n", n, is_even(n), is_odd(n));
    printf("is_even(1001) = %d\n", is_even(1001));
    for (i = 0; i < 6; i++) {
        const char *p = exprs[i];
        printf("%s = %d\n", exprs[i], parse_expr(&p));
    }
    return 0;
}
