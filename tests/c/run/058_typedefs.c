/* typedef of scalars, structs, pointers and arrays, and typedefs of typedefs */
#include <stdio.h>

typedef unsigned char byte;
typedef long long i64;
typedef unsigned int uint;
typedef uint count_t;
typedef int vec3[3];
typedef char name_t[16];
typedef struct employee {
    name_t name;
    int age;
    double salary;
} Employee;
typedef Employee *EmployeePtr;
typedef const char *cstr;
typedef struct node Node;
struct node {
    int value;
    Node *next;
};

static i64 dot(const vec3 a, const vec3 b)
{
    return (i64)a[0] * b[0] + (i64)a[1] * b[1] + (i64)a[2] * b[2];
}

static void raise_salary(EmployeePtr e, double pct)
{
    e->salary = e->salary * (1.0 + pct / 100.0);
    e->age++;
}

int main(void)
{
    byte b = 250;
    count_t n = 3;
    vec3 u = { 1, 2, 3 };
    vec3 v = { -4, 5, 6 };
    Employee staff[2] = { { "alice", 30, 5000.0 }, { "bob", 45, 6200.5 } };
    EmployeePtr p = &staff[1];
    cstr greeting = "typedef'd string";
    Node n3 = { 3, NULL }, n2 = { 2, &n3 }, n1 = { 1, &n2 };
    Node *it;
    int i;

    b += 10;
    printf("byte wraps to %u, sizeof(byte)=%d sizeof(i64)=%d\n", b, (int)sizeof(byte), (int)sizeof(i64));
    printf("count %u, sizeof(vec3)=%d sizeof(name_t)=%d\n", n, (int)sizeof(vec3), (int)sizeof(name_t));
    printf("dot = %lld\n", dot(u, v));
    raise_salary(p, 10.0);
    raise_salary(&staff[0], 2.5);
    for (i = 0; i < 2; i++)
        printf("%s age %d salary %.2f\n", staff[i].name, staff[i].age, staff[i].salary);
    printf("%s\n", greeting);
    for (it = &n1; it != NULL; it = it->next)
        printf("node %d\n", it->value);
    {
        i64 big = (i64)1 << 40;
        uint small = (uint)big;
        printf("big %lld small %u\n", big, small);
    }
    return 0;
}
