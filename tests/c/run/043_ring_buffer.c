/* a fixed-size ring buffer of ints: push with overwrite, pop, wrap-around indices */
#include <stdio.h>

#define CAP 5

struct ring {
    int data[CAP];
    int head;   /* next slot to read */
    int count;
    int dropped;
};

static void ring_init(struct ring *r)
{
    r->head = 0;
    r->count = 0;
    r->dropped = 0;
}

static void ring_push(struct ring *r, int v)
{
    int tail = (r->head + r->count) % CAP;
    r->data[tail] = v;
    if (r->count == CAP) {
        r->head = (r->head + 1) % CAP;
        r->dropped++;
    } else {
        r->count++;
    }
}

static int ring_pop(struct ring *r, int *out)
{
    if (r->count == 0)
        return 0;
    *out = r->data[r->head];
    r->head = (r->head + 1) % CAP;
    r->count--;
    return 1;
}

static void ring_show(const struct ring *r)
{
    int i;
    printf("[head=%d count=%d dropped=%d]", r->head, r->count, r->dropped);
    for (i = 0; i < r->count; i++)
        printf(" %d", r->data[(r->head + i) % CAP]);
    printf("\n");
}

int main(void)
{
    struct ring r;
    int v, i;
    int sum = 0;
    ring_init(&r);
    for (i = 1; i <= 3; i++)
        ring_push(&r, i * 10);
    ring_show(&r);
    while (ring_pop(&r, &v))
        printf("popped %d\n", v);
    ring_show(&r);
    for (i = 1; i <= 12; i++) {
        ring_push(&r, i);
        if (i % 4 == 0) {
            ring_pop(&r, &v);
            printf("i=%d popped %d: ", i, v);
            ring_show(&r);
        }
    }
    while (ring_pop(&r, &v))
        sum += v;
    printf("sum of remaining = %d, popped from empty: %d\n", sum, ring_pop(&r, &v));
    return 0;
}
