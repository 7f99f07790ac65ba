/* struct members that are arrays: fixed-capacity vectors, matrices and strings in structs */
#include <stdio.h>
#include <string.h>

struct intvec {
    int len;
    int items[8];
};

struct matrix {
    int rows, cols;
    double cell[3][3];
};

struct record {
    char key[8];
    char value[24];
    unsigned char flags[4];
};

static void vec_push(struct intvec *v, int x)
{
    if (v->len < 8)
        v->items[v->len++] = x;
}

static struct intvec vec_doubled(struct intvec v)
{
    int i;
    for (i = 0; i < v.len; i++)
        v.items[i] *= 2;
    return v;
}

static void vec_print(const char *label, const struct intvec *v)
{
    int i;
    printf("%s (%d):", label, v->len);
    for (i = 0; i < v->len; i++)
        printf(" %d", v->items[i]);
    printf("\n");
}

int main(void)
{
    struct intvec v = { 0, { 0 } };
    struct intvec w;
    struct matrix m = { 2, 3, { { 1.0, 2.0, 3.0 }, { 4.0, 5.0, 6.0 } } };
    struct record recs[2];
    int i, j;

    for (i = 1; i <= 10; i++)
        vec_push(&v, i * i);
    vec_print("v", &v);
    w = vec_doubled(v);
    vec_print("w", &w);
    vec_print("v unchanged", &v);
    for (i = 0; i < m.rows; i++) {
        double rs = 0.0;
        for (j = 0; j < m.cols; j++)
            rs += m.cell[i][j];
        printf("row %d sum %.1f\n", i, rs);
    }
    m.cell[2][2] = 9.5;
    printf("m.cell[2][2]=%.1f m.cell[2][0]=%.1f\n", m.cell[2][2], m.cell[2][0]);
    for (i = 0; i < 2; i++) {
        sprintf(recs[i].key, "k%d", i);
        strcpy(recs[i].value, i ? "second value" : "first");
        memset(recs[i].flags, i + 1, sizeof recs[i].flags);
    }
    recs[1].flags[2] = 200;
    strcat(recs[0].value, "!");
    for (i = 0; i < 2; i++)
        printf("%s=%s flags %u %u %u %u\n", recs[i].key, recs[i].value,
               recs[i].flags[0], recs[i].flags[1], recs[i].flags[2], recs[i].flags[3]);
    recs[0] = recs[1];
    recs[1].value[0] = 'S';
    printf("copied: %s %s\n", recs[0].value, recs[1].value);
    printf("sizeof(struct record)=%d sizeof(struct intvec)=%d\n", (int)sizeof(struct record), (int)sizeof(struct intvec));
    return 0;
}
