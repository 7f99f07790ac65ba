/* math.h: sin cos tan atan2 sqrt fabs exp log pow floor ceil fmod and M_PI */
#include <stdio.h>
#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int main(void)
{
    double angles[] = { 0.0, 30.0, 45.0, 60.0, 120.0 };
    int i;
    for (i = 0; i < 5; i++) {
        double r = angles[i] * M_PI / 180.0;
        printf("deg %.1f: sin %.6f cos %.6f tan %.6f\n", angles[i], sin(r), cos(r), tan(r));
    }
    printf("atan2(1,1) = %.6f\n", atan2(1.0, 1.0));
    printf("atan2(-1,-1) = %.6f\n", atan2(-1.0, -1.0));
    printf("atan2(0.5,-2) = %.6f\n", atan2(0.5, -2.0));
    printf("sqrt(2) = %.6f, sqrt(144) = %.6f\n", sqrt(2.0), sqrt(144.0));
    printf("fabs(-3.25) = %.6f, fabs(2) = %.6f\n", fabs(-3.25), fabs(2.0));
    printf("exp(1) = %.6f, exp(-2) = %.6f\n", exp(1.0), exp(-2.0));
    printf("log(10) = %.6f, log(exp(3)) = %.6f\n", log(10.0), log(exp(3.0)));
    printf("pow(2,10) = %.6f, pow(9,0.5) = %.6f, pow(1.5,3) = %.6f\n", pow(2.0, 10.0), pow(9.0, 0.5), pow(1.5, 3.0));
    printf("floor(2.7) = %.6f, floor(-2.3) = %.6f\n", floor(2.7), floor(-2.3));
    printf("ceil(2.3) = %.6f, ceil(-2.7) = %.6f\n", ceil(2.3), ceil(-2.7));
    printf("fmod(10,3) = %.6f, fmod(-10,3) = %.6f, fmod(5.5,2) = %.6f\n", fmod(10.0, 3.0), fmod(-10.0, 3.0), fmod(5.5, 2.0));
    printf("M_PI = %.6f\n", M_PI);
    {
        /* numeric integration of sin on [0, pi] with the midpoint rule */
        int steps = 1000;
        double h = M_PI / steps;
        double acc = 0.0;
        for (i = 0; i < steps; i++)
            acc += sin((i + 0.5) * h) * h;
        printf("integral sin 0..pi = %.6f\n", acc);
    }
    {
        /* distance between points */
        double px[] = { 0.0, 3.0, 3.0, -1.0 };
        double py[] = { 0.0, 4.0, 0.0, 2.0 };
        double total = 0.0;
        for (i = 1; i < 4; i++) {
            double dx = px[i] - px[i - 1], dy = py[i] - py[i - 1];
            double dist = sqrt(dx * dx + dy * dy);
            total += dist;
            printf("segment %d length %.6f\n", i, dist);
        }
        printf("path length %.6f\n", total);
    }
    printf("(int)floor(-0.5) = %d, (int)ceil(-0.5) = %d\n", (int)floor(-0.5), (int)ceil(-0.5));
    return 0;
}
