/* truncating casts: double to int (negative too), int to char, unsigned wrap-around */
#include <stdio.h>

int main(void)
{
    double vals[6] = { 3.7, -3.7, 0.999, -0.999, 123456.5, -98765.25 };
    int i;
    int big = 1000;
    unsigned u;
    long l;

    for (i = 0; i < 6; i++) {
        int t = (int)vals[i];
        long lt = (long)(vals[i] * 10.0);
        printf("%.3f -> %d, x10 -> %ld\n", vals[i], t, lt);
    }
    printf("(char)1000 = %d\n", (char)big);
    printf("(unsigned char)1000 = %d\n", (unsigned char)big);
    printf("(short)100000 = %d\n", (short)100000);
    printf("(unsigned short)-1 = %d\n", (unsigned short)-1);
    printf("(signed char)-129 = %d\n", (signed char)-129);
    u = (unsigned)-5;
    printf("(unsigned)-5 = %u\n", u);
    l = (long)u;
    printf("(long)(unsigned)-5 = %ld\n", l);
    printf("(int)4294967295u = %d\n", (int)4294967295u);
    printf("(int)3000000000u = %d\n", (int)3000000000u);
    printf("(unsigned)(long)-1 = %u\n", (unsigned)(long)-1);
    printf("(int)0x123456789L = %d\n", (int)0x123456789L);
    printf("(unsigned char)(-1.0 + 256) = %u\n", (unsigned char)(-1.0 + 256));
    {
        float f = -2.5f;
        int fi = (int)f;
        double d = (double)(float)0.1;
        printf("(int)-2.5f = %d\n", fi);
        printf("(double)(float)0.1 = %.12f\n", d);
        printf("(float)16777217 = %.1f\n", (float)16777217);
    }
    {
        char c = 'z';
        int n = c;
        unsigned char uc = (unsigned char)(c + 10);
        char back = (char)(uc + 100);
        printf("c=%d uc=%u back=%d\n", n, uc, back);
    }
    {
        int k;
        unsigned char acc = 0;
        for (k = 0; k < 20; k++)
            acc = (unsigned char)(acc + 37);
        printf("acc wrap = %u\n", acc);
    }
    return 0;
}
