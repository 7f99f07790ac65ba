/* integer promotions: char + char, unsigned char arithmetic, short truncation */
#include <stdio.h>

int main(void)
{
    char a = 100, b = 100;
    unsigned char ua = 200, ub = 100;
    short s = 32767;
    unsigned short us = 65535;
    signed char sc = 127;
    int sum;
    unsigned char uc_sum;
    char c_sum;

    sum = a + b;
    printf("char+char as int: %d\n", sum);
    c_sum = a + b;
    printf("char+char truncated: %d\n", c_sum);
    printf("uchar+uchar as int: %d\n", ua + ub);
    uc_sum = ua + ub;
    printf("uchar+uchar truncated: %u\n", uc_sum);
    printf("uchar - uchar: %d\n", ub - ua);
    printf("sizeof(a + b) = %d\n", (int)sizeof(a + b));
    printf("sizeof(ua) = %d, sizeof(+ua) = %d\n", (int)sizeof(ua), (int)sizeof(+ua));

    s = s + 1;
    printf("short 32767 + 1 -> %d\n", s);
    us = us + 1;
    printf("ushort 65535 + 1 -> %u\n", us);
    sc = sc + 1;
    printf("schar 127 + 1 -> %d\n", sc);
    s = -32768;
    s = s - 1;
    printf("short -32768 - 1 -> %d\n", s);

    ua = 255;
    printf("~ua = %d\n", ~ua);
    printf("ua << 4 = %d\n", ua << 4);
    ua = ua << 4;
    printf("ua after <<= 4 truncated: %u\n", ua);
    {
        unsigned char x = 250;
        int k;
        for (k = 0; k < 10; k++) {
            x++;
            printf("%u ", x);
        }
        printf("\n");
    }
    {
        short m = 300;
        char t = (char)m;
        unsigned char ut = (unsigned char)m;
        printf("300 as char %d, as uchar %u\n", t, ut);
        m = (short)(m * 200);
        printf("300*200 as short %d\n", m);
    }
    return 0;
}
