/* printf conversions: %d %i %u %ld %lu %x %X %o %c %s %f %e %g %% and their widths */
#include <stdio.h>

int main(void)
{
    int n = 255;
    int neg = -42;
    unsigned u = 3000000000u;
    long l = -1234567890123L;
    unsigned long ul = 9876543210UL;
    double d = 3.14159265358979;
    double small = 0.000123456;
    double large = 123456789.0;

    printf("%%d: %d %d\n", n, neg);
    printf("%%i: %i %i\n", n, neg);
    printf("%%u: %u\n", u);
    printf("%%ld: %ld, %%lu: %lu\n", l, ul);
    printf("%%x: %x %%X: %X %%o: %o\n", n, n, n);
    printf("%%x of unsigned: %x, %%lx: %lx\n", u, ul);
    printf("%%c: %c%c%c\n", 'C', 'E', 83);
    printf("%%s: %s\n", "string");
    printf("%%f: %f %f %f\n", d, small, large);
    printf("%%e: %e %e %e\n", d, small, large);
    printf("%%g: %g %g %g\n", d, small, large);
    printf("%%g more: %g %g %g %g\n", 100000.0, 1000000.0, 0.0001, 0.00001);
    printf("%%E: %E %%G: %G\n", large, small);
    printf("100%% done\n");
    printf("[%5d] [%-5d] [%05d]\n", 42, 42, 42);
    printf("[%8.3f] [%-8.2f] [%.0f]\n", d, d, d);
    printf("[%10.3e] [%.2e]\n", large, small);
    printf("[%.3s] [%10s] [%-10s]\n", "abcdef", "right", "left");
    printf("[%.5d] [%8.5d]\n", 42, -42);
    printf("[%lld] [%llu] [%llx]\n", -5LL, 18446744073709551615ULL, 255ULL);
    printf("[%hd] [%hu] [%hhd] [%hhu]\n", (short)-3, (unsigned short)65000, (signed char)-7, (unsigned char)250);
    printf("[%*d] [%-*d] [%.*f]\n", 6, 7, 6, 7, 2, 2.71828);
    printf("[%c] [%3c] [%-3c]\n", 'x', 'y', 'z');
    printf("%s=%d, %s=%u\n", "zero", 0, "max", 4294967295u);
    printf("%f %f\n", -0.5, 1.0 / 8.0);
    printf("%.10f\n", 1.0 / 3.0);
    return 0;
}
