/* nested switch statements, break inside inner switch, switch inside loops with continue */
#include <stdio.h>

enum shape { CIRCLE, SQUARE, TRIANGLE };
enum size { SMALL, MEDIUM, LARGE };

static int price(enum shape s, enum size z)
{
    int p = 0;
    switch (s) {
    case CIRCLE:
        switch (z) {
        case SMALL: p = 1; break;
        case MEDIUM: p = 2; break;
        default: p = 4; break;
        }
        p *= 10;
        break;
    case SQUARE:
        switch (z) {
        case LARGE:
            p += 100;
        case MEDIUM:
            p += 50;
        case SMALL:
            p += 5;
        }
        break;
    default:
        p = -1;
        switch (z) {
        case SMALL:
            break;
        default:
            p = -2;
        }
    }
    return p;
}

int main(void)
{
    int s, z, i;
    int total = 0;
    for (s = CIRCLE; s <= TRIANGLE; s++)
        for (z = SMALL; z <= LARGE; z++) {
            int p = price((enum shape)s, (enum size)z);
            printf("shape %d size %d price %d\n", s, z, p);
            total += p;
        }
    printf("total %d\n", total);
    for (i = 0; i < 8; i++) {
        switch (i % 4) {
        case 0:
            continue;
        case 1:
            switch (i) {
            case 1: printf("one "); break;
            case 5: printf("five "); break;
            }
            break;
        default:
            printf("[%d] ", i);
        }
        printf("end%d ", i);
    }
    printf("\n");
    return total % 100;
}
