/* float vs double precision, printed with %.9g and %.17g, and float arithmetic */
#include <stdio.h>

int main(void)
{
    float f = 0.1f;
    double d = 0.1;
    float fs = 0.0f;
    double ds = 0.0;
    int i;

    printf("f = %.9g\n", f);
    printf("d = %.17g\n", d);
    printf("(double)f = %.17g\n", (double)f);
    for (i = 0; i < 10; i++) {
        fs += f;
        ds += d;
    }
    printf("fs = %.9g\n", fs);
    printf("ds = %.17g\n", ds);
    printf("fs == 1.0f: %d, ds == 1.0: %d\n", fs == 1.0f, ds == 1.0);
    printf("1/3 float %.9g double %.17g\n", 1.0f / 3.0f, 1.0 / 3.0);
    printf("2/3 float %.9g double %.17g\n", 2.0f / 3.0f, 2.0 / 3.0);
    {
        float big = 16777216.0f;
        float bigger = big + 1.0f;
        printf("16777216f + 1 = %.9g\n", bigger);
        printf("16777216.0 + 1 = %.17g\n", 16777216.0 + 1.0);
    }
    {
        float x = 1.0f;
        double y = 1.0;
        int n;
        for (n = 0; n < 5; n++) {
            x = x * 1.1f;
            y = y * 1.1;
            printf("n=%d x=%.9g y=%.17g\n", n, x, y);
        }
    }
    {
        double h = 0.5;
        float g = 0.25f;
        double mix = h + g;
        printf("mix = %.17g, %f, %e, %g\n", mix, mix, mix, mix);
        printf("float*int: %.9g\n", g * 3);
        printf("int/double: %.17g\n", 7 / 4.0);
    }
    printf("1e10f = %.9g, 1e-5 = %.17g\n", 1e10f, 1e-5);
    return 0;
}
