/* exit(3) from inside nested loops in a helper, after output; static local counts calls */
#include <stdio.h>
#include <stdlib.h>

static int check_cell(int r, int c)
{
    static int calls = 0;
    calls++;
    if (r * c == 12) {
        printf("cell (%d,%d) hit after %d calls\n", r, c, calls);
        return calls;
    }
    return 0;
}

static void scan(void)
{
    int r, c;
    for (r = 1; r < 10; r++) {
        for (c = 1; c < 10; c++) {
            int n = check_cell(r, c);
            if (n > 30) {
                printf("giving up at row %d col %d\n", r, c);
                fflush(stdout);
                exit(3);
            }
        }
        printf("row %d done\n", r);
    }
}

int main(void)
{
    printf("scanning\n");
    scan();
    printf("unreachable\n");
    return 0;
}
