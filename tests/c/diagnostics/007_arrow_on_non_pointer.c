/* error: '->' applied to a struct value, not a pointer to struct */
struct pair {
    int a, b;
};

int main(void)
{
    struct pair p = { 1, 2 };
    int r;
    r = p->a;
    return r;
}
