/* struct assignment, passing and returning structs by value (the callee's copy is independent) */
#include <stdio.h>

struct vec {
    int x, y, z;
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
    r.z = a.z + b.z;
    return r;
}

static int mutate(struct rect r)
{
    r.w = 1000;
    r.corner.x = -1;
    r.name[0] = 'Z';
    return r.w + r.corner.x;
}

static struct rect grow(struct rect r, int by)
{
    r.w += by;
    r.h += by;
    r.name[1] = '+';
    return r;
}

static void print_rect(const char *label, struct rect r)
{
    printf("%s: (%d,%d,%d) %dx%d %s\n", label, r.corner.x, r.corner.y, r.corner.z, r.w, r.h, r.name);
}

int main(void)
{
    struct vec a = { 1, 2, 3 };
    struct vec b = { 10, 20, 30 };
    struct vec c;
    struct rect r1 = { { 5, 6, 7 }, 3, 4, "box" };
    struct rect r2;

    c = add(a, b);
    printf("c = %d %d %d\n", c.x, c.y, c.z);
    c = add(c, c);
    printf("c = %d %d %d\n", c.x, c.y, c.z);
    b = a;
    b.x = 99;
    printf("a.x = %d, b.x = %d\n", a.x, b.x);

    printf("mutate returned %d\n", mutate(r1));
    print_rect("r1 after mutate", r1);
    r2 = grow(r1, 10);
    print_rect("r1", r1);
    print_rect("r2", r2);
    r2.name[0] = 'B';
    r1 = r2;
    r2.corner.y = 0;
    print_rect("r1 = r2", r1);
    print_rect("r2 changed", r2);
    {
        struct vec arr[3];
        int i;
        arr[0] = a;
        for (i = 1; i < 3; i++)
            arr[i] = add(arr[i - 1], a);
        for (i = 0; i < 3; i++)
            printf("arr[%d] = %d %d %d\n", i, arr[i].x, arr[i].y, arr[i].z);
    }
    return 0;
}
