/* grid flood fill on a 2-D char array with an explicit stack; region counting */
#include <stdio.h>

#define H 8
#define W 12

static char grid[H][W + 1] = {
    "..##........",
    "..##..###...",
    "......#.#...",
    "####..###...",
    "...#........",
    "...#..#####.",
    "...#..#...#.",
    "...#..#####.",
};

static int fill(int sr, int sc, char from, char to)
{
    int stack[H * W][2];
    int sp = 0, filled = 0;
    stack[sp][0] = sr;
    stack[sp][1] = sc;
    sp++;
    while (sp > 0) {
        int r, c;
        sp--;
        r = stack[sp][0];
        c = stack[sp][1];
        if (r < 0 || r >= H || c < 0 || c >= W || grid[r][c] != from)
            continue;
        grid[r][c] = to;
        filled++;
        stack[sp][0] = r + 1; stack[sp][1] = c; sp++;
        stack[sp][0] = r - 1; stack[sp][1] = c; sp++;
        stack[sp][0] = r; stack[sp][1] = c + 1; sp++;
        stack[sp][0] = r; stack[sp][1] = c - 1; sp++;
    }
    return filled;
}

int main(void)
{
    int r, c;
    int regions = 0;
    char label = 'a';
    for (r = 0; r < H; r++)
        for (c = 0; c < W; c++)
            if (grid[r][c] == '.') {
                int n = fill(r, c, '.', label);
                printf("region %c at (%d,%d) size %d\n", label, r, c, n);
                label++;
                regions++;
            }
    for (r = 0; r < H; r++)
        printf("%s\n", grid[r]);
    printf("regions: %d\n", regions);
    return regions;
}
