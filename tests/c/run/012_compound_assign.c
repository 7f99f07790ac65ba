/* all ten compound assignment operators on ints, unsigned, chars and array elements */
#include <stdio.h>

int main(void)
{
    int x = 100;
    unsigned u = 0xF0F0u;
    char c = 10;
    int arr[3] = { 1, 2, 3 };
    long l = 5;

    x += 7;   printf("+= %d\n", x);
    x -= 20;  printf("-= %d\n", x);
    x *= 3;   printf("*= %d\n", x);
    x /= 4;   printf("/= %d\n", x);
    x %= 17;  printf("%%= %d\n", x);
    x <<= 3;  printf("<<= %d\n", x);
    x >>= 1;  printf(">>= %d\n", x);
    x &= 0x1C; printf("&= %d\n", x);
    x |= 0x41; printf("|= %d\n", x);
    x ^= 0xFF; printf("^= %d\n", x);

    u += 0x10u; u -= 1u; u *= 3u; u /= 5u; u %= 10000u;
    printf("u arith %u\n", u);
    u <<= 4; u >>= 2; u &= 0xFFFu; u |= 0x8000u; u ^= 0x0F0Fu;
    printf("u bits %#x\n", u);

    c += 100;
    printf("char += %d\n", c);
    c -= 120;
    printf("char -= %d\n", c);
    c *= 2;
    printf("char *= %d\n", c);
    c += 100;
    printf("char wraps %d\n", c);

    arr[0] += 10;
    arr[1] *= arr[0];
    arr[2] <<= arr[0] - 9;
    arr[arr[0] - 11] ^= 7;
    printf("arr %d %d %d\n", arr[0], arr[1], arr[2]);

    l *= 1000000000L;
    l /= 3;
    printf("long %ld\n", l);
    {
        double d = 1.5;
        d += 2;
        d *= 3;
        d -= 0.5;
        d /= 4;
        printf("double %f\n", d);
        x = 10;
        x += 2.75;
        printf("int += 2.75 -> %d\n", x);
        x *= 1.5;
        printf("int *= 1.5 -> %d\n", x);
    }
    {
        int a = 3, b = 4;
        a += b -= 1;
        printf("a=%d b=%d\n", a, b);
    }
    return 0;
}
