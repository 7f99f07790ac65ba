/* pre/post increment and decrement on ints, chars, pointers, array elements, struct members */
#include <stdio.h>

struct counter {
    int hits;
    char tag;
    long total;
};

int main(void)
{
    int i = 5;
    int a, b;
    char ch = 'a';
    int arr[5] = { 10, 20, 30, 40, 50 };
    int *p = arr;
    struct counter cnt = { 0, 'x', 100L };
    struct counter *cp = &cnt;

    a = i++;
    b = ++i;
    printf("i=%d a=%d b=%d\n", i, a, b);
    a = i--;
    b = --i;
    printf("i=%d a=%d b=%d\n", i, a, b);

    printf("ch=%c ", ch++);
    printf("ch=%c ", ch);
    printf("ch=%c\n", ++ch);
    ch--;
    printf("after dec %c\n", ch);

    printf("*p++ = %d\n", *p++);
    printf("*p = %d\n", *p);
    printf("*++p = %d\n", *++p);
    printf("++*p = %d\n", ++*p);
    printf("(*p)++ = %d\n", (*p)++);
    printf("*p = %d\n", *p);
    p--;
    printf("after p-- *p = %d\n", *p);
    --p;
    printf("after --p *p = %d\n", *p);

    arr[3]++;
    ++arr[4];
    arr[0]--;
    a = arr[1]++ + ++arr[2];
    printf("arr: %d %d %d %d %d, a=%d\n", arr[0], arr[1], arr[2], arr[3], arr[4], a);

    cnt.hits++;
    ++cnt.hits;
    cp->hits++;
    cnt.tag++;
    cp->total--;
    --cp->total;
    printf("cnt: hits=%d tag=%c total=%ld\n", cnt.hits, cnt.tag, cnt.total);
    a = cp->hits++;
    printf("cp->hits++ = %d, now %d\n", a, cp->hits);
    {
        unsigned u = 0;
        u--;
        printf("0u-- = %u\n", u);
        u++;
        printf("back to %u\n", u);
        signed char sc = 127;
        sc++;
        printf("schar 127++ = %d\n", sc);
    }
    {
        char s[] = "hello";
        char *q = s;
        int n = 0;
        while (*q++)
            n++;
        printf("len via post-inc = %d, q - s = %d\n", n, (int)(q - s));
    }
    return 0;
}
