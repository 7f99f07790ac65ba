/* geometry with math.h: polygon area, angles, rounding; abs, float vs double, negative / and % */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

struct pt {
    double x, y;
};

static double area(const struct pt *p, int n)
{
    double a = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        const struct pt *q = &p[(i + 1) % n];
        a += p[i].x * q->y - q->x * p[i].y;
    }
    return fabs(a) / 2.0;
}

static const char *quadrant(double x, double y)
{
    return x >= 0 ? (y >= 0 ? "I" : "IV") : (y >= 0 ? "II" : "III");
}

static const char *octant_name(int o)
{
    switch (o) {
    case 0: return "east";
    default: return "diagonal";
    case 2: return "north";
    case 4: return "west";
    case 6: return "south";
    }
}

int main(void)
{
    struct pt poly[5] = { { 0, 0 }, { 4, 0 }, { 4, 3 }, { 2, 5 }, { 0, 3 } };
    int i;
    float fr = 1.0f / 7.0f;
    double dr = 1.0 / 7.0;
    printf("area = %.6f\n", area(poly, 5));
    for (i = 0; i < 5; i++) {
        double ang = atan2(poly[i].y - 2.0, poly[i].x - 2.0);
        double deg = ang * 180.0 / M_PI;
        int oct = (int)floor(fmod(deg + 360.0 + 22.5, 360.0) / 45.0);
        printf("%-10s| angle %8.3f deg, quadrant %-3s %s\n", "vertex", deg, quadrant(poly[i].x - 2.0, poly[i].y - 2.0), octant_name(oct));
    }
    for (i = 0; i <= 4; i++) {
        double t = i * M_PI / 4.0;
        printf("t=%5.2f sin=%9.6f cos=%9.6f exp=%.6f log1p=%.6f\n", t, sin(t), cos(t), exp(-t), log(1.0 + t));
    }
    printf("tan(pi/8)=%.6f pow(2,0.5)=%.6f sqrt(2)=%.6f ceil(-1.5)=%.6f\n", tan(M_PI / 8), pow(2.0, 0.5), sqrt(2.0), ceil(-1.5));
    printf("float 1/7 = %.9g, double 1/7 = %.17g, diff = %.3e\n", fr, dr, fabs((double)fr - dr));
    printf("abs: %d %d %d\n", abs(-12), abs(12), abs(-7 / 2));
    for (i = -7; i <= 7; i += 7) {
        int m = i % 3, q = i / 3;
        if (i != 0)
            if (m < 0)
                printf("%d / 3 = %d rem %d (negative)\n", i, q, m);
            else
                printf("%d / 3 = %d rem %d\n", i, q, m);
        else
            printf("zero\n");
    }
    return 0;
}
