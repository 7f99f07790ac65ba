/* a bank queue simulation using rand() after srand(7), an array queue and statistics */
#include <stdio.h>
#include <stdlib.h>

#define QCAP 64

struct queue {
    int items[QCAP];
    int head, tail, size;
};

static void enqueue(struct queue *q, int v)
{
    q->items[q->tail] = v;
    q->tail = (q->tail + 1) % QCAP;
    q->size++;
}

static int dequeue(struct queue *q)
{
    int v = q->items[q->head];
    q->head = (q->head + 1) % QCAP;
    q->size--;
    return v;
}

int main(void)
{
    struct queue q = { { 0 }, 0, 0, 0 };
    int t;
    int served = 0, total_wait = 0, max_len = 0;
    int busy_until = 0;
    srand(7);
    for (t = 0; t < 60; t++) {
        int r = rand() % 10;
        if (r < 4) {
            enqueue(&q, t);
            if (q.size > max_len)
                max_len = q.size;
        }
        if (t >= busy_until && q.size > 0) {
            int arrived = dequeue(&q);
            int service = 1 + rand() % 3;
            total_wait += t - arrived;
            served++;
            busy_until = t + service;
            if (served <= 8)
                printf("t=%d serve customer from t=%d for %d, queue %d\n", t, arrived, service, q.size);
        }
    }
    printf("served %d, left in queue %d, max queue %d\n", served, q.size, max_len);
    if (served > 0)
        printf("average wait %.3f\n", (double)total_wait / served);
    return 0;
}
