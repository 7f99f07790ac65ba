/* object-like and function-like macros: parenthesised args, nesting, macros using macros, #undef */
#include <stdio.h>

#define WIDTH 8
#define HEIGHT (WIDTH / 2)
#define AREA (WIDTH * HEIGHT)
#define SQ(x) ((x) * (x))
#define CUBE(x) (SQ(x) * (x))
#define BAD_SQ(x) x * x
#define ADD(a, b) ((a) + (b))
#define MUL3(a, b, c) ((a) * (b) * (c))
#define AVG(a, b) (ADD(a, b) / 2)
#define IS_EVEN(n) (((n) % 2) == 0)
#define SWAP_INT(a, b) do { int swap_tmp_ = (a); (a) = (b); (b) = swap_tmp_; } while (0)
#define LIMIT 10
#define EMPTY
#define GREETING "hello" " " "macro"
#define NEG(x) (-(x))
#define TWICE(f, x) f(f(x))

int main(void)
{
    int a = 3, b = 7;
    int i;
    printf("WIDTH=%d HEIGHT=%d AREA=%d\n", WIDTH, HEIGHT, AREA);
    printf("SQ(a+1)=%d BAD_SQ(a+1)=%d\n", SQ(a + 1), BAD_SQ(a + 1));
    printf("CUBE(2+1)=%d\n", CUBE(2 + 1));
    printf("ADD(a, b) * 2 = %d\n", ADD(a, b) * 2);
    printf("MUL3(1+1, 2+2, 3)=%d\n", MUL3(1 + 1, 2 + 2, 3));
    printf("AVG(a, b)=%d\n", AVG(a, b));
    printf("NEG(NEG(5))=%d TWICE(SQ, 3)=%d TWICE(NEG, 4)=%d\n", NEG(NEG(5)), TWICE(SQ, 3), TWICE(NEG, 4));
    for (i = 0; i < 5; i++)
        printf("%d even? %d\n", i, IS_EVEN(i));
    SWAP_INT(a, b);
    printf("after swap a=%d b=%d\n", a, b);
    if (a > b)
        SWAP_INT(a, b);
    else
        printf("not swapped\n");
    printf("a=%d b=%d\n", a, b);
    printf("LIMIT=%d%s\n", LIMIT EMPTY, EMPTY "");
#undef LIMIT
#define LIMIT 20
    printf("LIMIT redefined=%d\n", LIMIT);
#undef LIMIT
#ifdef LIMIT
    printf("LIMIT still defined\n");
#else
    printf("LIMIT undefined\n");
#endif
    printf("%s\n", GREETING);
#undef SQ
#define SQ(x) ((x) + (x))
    printf("SQ now doubles: %d, CUBE(3) uses new SQ: %d\n", SQ(5), CUBE(3));
    return 0;
}
