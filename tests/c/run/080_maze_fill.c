/* recursive flood fill and BFS distances on a 2-D int grid (second flood-fill program) */
#include <stdio.h>

#define R 6
#define C 9

static int maze[R][C] = {
    { 0, 0, 1, 0, 0, 0, 0, 1, 0 },
    { 1, 0, 1, 0, 1, 1, 0, 1, 0 },
    { 0, 0, 0, 0, 1, 0, 0, 0, 0 },
    { 0, 1, 1, 1, 1, 1, 1, 1, 1 },
    { 0, 0, 0, 0, 1, 0, 0, 0, 0 },
    { 1, 1, 1, 0, 1, 1, 1, 1, 0 },
};

static int fill(int g[][C], int r, int c, int color)
{
    if (r < 0 || r >= R || c < 0 || c >= C || g[r][c] != 0)
        return 0;
    g[r][c] = color;
    return 1 + fill(g, r + 1, c, color) + fill(g, r - 1, c, color)
             + fill(g, r, c + 1, color) + fill(g, r, c - 1, color);
}

static void bfs(int dist[][C], int sr, int sc)
{
    int qr[R * C], qc[R * C];
    int head = 0, tail = 0, i, j, d;
    int dr[4] = { 1, -1, 0, 0 }, dc[4] = { 0, 0, 1, -1 };
    for (i = 0; i < R; i++)
        for (j = 0; j < C; j++)
            dist[i][j] = -1;
    dist[sr][sc] = 0;
    qr[tail] = sr;
    qc[tail++] = sc;
    while (head < tail) {
        int r = qr[head], c = qc[head++];
        for (d = 0; d < 4; d++) {
            int nr = r + dr[d], nc = c + dc[d];
            if (nr >= 0 && nr < R && nc >= 0 && nc < C && !maze[nr][nc] && dist[nr][nc] < 0) {
                dist[nr][nc] = dist[r][c] + 1;
                qr[tail] = nr;
                qc[tail++] = nc;
            }
        }
    }
}

int main(void)
{
    int g[R][C];
    int dist[R][C];
    int i, j, color = 2, regions = 0;
    for (i = 0; i < R; i++)
        for (j = 0; j < C; j++)
            g[i][j] = maze[i][j];
    for (i = 0; i < R; i++)
        for (j = 0; j < C; j++)
            if (g[i][j] == 0) {
                int n = fill(g, i, j, color);
                printf("region %d from (%d,%d): %d cells\n", color, i, j, n);
                color++;
                regions++;
            }
    bfs(dist, 0, 0);
    for (i = 0; i < R; i++) {
        for (j = 0; j < C; j++)
            printf("%3d", dist[i][j]);
        printf("   ");
        for (j = 0; j < C; j++)
            putchar(g[i][j] == 1 ? '#' : 'a' + g[i][j] - 2);
        putchar('\n');
    }
    printf("distance to (5,8): %d, regions %d\n", dist[5][8], regions);
    return 0;
}
