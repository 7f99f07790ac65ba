/* Structs passed, returned and assigned by value: the callee's copy is independent. */
#include <stdio.h>

struct vec {
    int x, y;
};

struct rect {
    struct vec corner;
    int w, h;
    char name[8];
};

static struct vec add(struct vec a, struct vec b)
{
    struct vec r;
    r.x = a.x + b.x;
    r.y = a.y + b.y;
    return r;
}

static struct rect grow(struct rect r, int by)
{
    r.w += by;
    r.name[0] = 'B';
    return r;
}

int main(void)
{
    struct vec a = { 1, 2 };
    struct vec b = a;
    struct rect r1 = { { 5, 6 }, 3, 4, "box" };
    struct rect r2 = grow(r1, 10);
    struct vec arr[3];

    b.x = 99;
    arr[0] = add(a, b);
    arr[1] = arr[0];
    r2.corner = arr[1];
    printf("%d %d | %d %s | %d %d %s\n", a.x, b.x, r1.w, r1.name, r2.w, r2.corner.x, r2.name);
    return 0;
}
