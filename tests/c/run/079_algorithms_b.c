/* second takes: matrix multiply with m[][4], 3-D partial init, ring buffer, nested-switch state machine, CRC */
#include <stdio.h>

static int grid3[2][2][3] = { { { 1, 2, 3 }, { 4 } }, { { 5, 6 } } };

static void mat_mul(int a[][4], int b[][4], int out[][4])
{
    int i, j, k;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            out[i][j] = 0;
            for (k = 0; k < 4; k++)
                out[i][j] += a[i][k] * b[k][j];
        }
}

enum st { IDLE, RUNNING, PAUSED, DONE };
enum ev { START, PAUSE, RESUME, STOP };

static enum st step(enum st s, enum ev e)
{
    switch (s) {
    case IDLE:
        switch (e) {
        case START: return RUNNING;
        default: return IDLE;
        }
    case RUNNING:
        switch (e) {
        case PAUSE: return PAUSED;
        case STOP: return DONE;
        default: break;
        }
        return RUNNING;
    case PAUSED:
        if (e == RESUME) return RUNNING;
        if (e == STOP) return DONE;
        return PAUSED;
    default:
        return DONE;
    }
}

int main(void)
{
    int a[4][4] = { { 1, 2 }, { 0, 1 }, { 3 }, { 0, 0, 0, 1 } };
    int b[4][4] = { { 2, 0, 0, 0 }, { 0, 2, 0, 0 }, { 0, 0, 2, 0 }, { 1, 1, 1, 1 } };
    int c[4][4];
    int ring[4], head = 0, count = 0;
    enum ev events[] = { PAUSE, START, PAUSE, PAUSE, RESUME, START, STOP, START };
    enum st s = IDLE;
    unsigned crc = 0xFFFFFFFFu;
    const char *msg = "ces";
    int i, j, k, fixed;

    mat_mul(a, b, c);
    for (i = 0; i < 4; i++)
        printf("%d %d %d %d\n", c[i][0], c[i][1], c[i][2], c[i][3]);
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++)
            for (k = 0; k < 3; k++)
                printf("%d%s", grid3[i][j][k], k == 2 ? (j == 1 ? "\n" : " | ") : ",");
    for (i = 1; i <= 7; i++) {
        ring[(head + count) % 4] = i * 11;
        if (count < 4) count++; else head = (head + 1) % 4;
    }
    printf("ring:");
    for (i = 0; i < count; i++)
        printf(" %d", ring[(head + i) % 4]);
    printf(" (head %d)\n", head);
    for (i = 0; i < 8; i++) {
        s = step(s, events[i]);
        printf("%d", (int)s);
    }
    printf(" final state %d\n", (int)s);
    for (; *msg; msg++) {
        crc ^= (unsigned char)*msg;
        for (k = 0; k < 8; k++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    printf("crc32(\"ces\") = %08x\n", ~crc);
    fixed = 3 << 8;                       /* 3.0 in 24.8 fixed point */
    fixed = fixed * 5 / 4;                /* * 1.25 */
    printf("fixed 3*1.25 = %d.%02d\n", fixed >> 8, (fixed & 255) * 100 / 256);
    return (int)s;
}
