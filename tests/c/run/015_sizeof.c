/* sizeof of types, expressions, arrays and structs with padding */
#include <stdio.h>

struct padded {
    char c;
    int i;
    char d;
};

struct packed_order {
    int i;
    char c;
    char d;
};

struct with_double {
    char c;
    double d;
    short s;
};

struct nested {
    struct padded p;
    char tail[3];
    long l;
};

int main(void)
{
    int arr[17];
    char buf[33];
    double darr[4][5];
    struct padded ps;
    int x = 5;
    long n;

    printf("char %zu short %zu int %zu long %zu\n",
           sizeof(char), sizeof(short), sizeof(int), sizeof(long));
    printf("float %zu double %zu ptr %zu\n", sizeof(float), sizeof(double), sizeof(int *));
    printf("arr %zu elems %zu\n", sizeof arr, sizeof arr / sizeof arr[0]);
    printf("buf %zu\n", sizeof(buf));
    printf("darr %zu row %zu elem %zu\n", sizeof darr, sizeof darr[0], sizeof darr[0][0]);
    printf("padded %zu packed_order %zu with_double %zu nested %zu\n",
           sizeof(struct padded), sizeof(struct packed_order),
           sizeof(struct with_double), sizeof(struct nested));
    printf("ps %zu ps.c %zu ps.i %zu\n", sizeof ps, sizeof ps.c, sizeof(ps.i));
    printf("sizeof x++ = %zu, x still %d\n", sizeof x++, x);
    printf("sizeof(x + 1L) = %zu, sizeof(x * 1.0) = %zu\n", sizeof(x + 1L), sizeof(x * 1.0));
    printf("sizeof 'a' = %zu, sizeof \"abc\" = %zu\n", sizeof 'a', sizeof "abc");
    n = (long)(sizeof(struct nested) * 2);
    printf("n = %ld, as int %d\n", n, (int)sizeof(struct with_double));
    {
        struct padded many[10];
        int *ip = arr;
        printf("many %zu, ip %zu, *ip %zu\n", sizeof many, sizeof ip, sizeof *ip);
        printf("many[3].d %zu\n", sizeof many[3].d);
    }
    return 0;
}
