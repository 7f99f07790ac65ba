/* error: assignment to a non-lvalue (the result of a function call) */
static int f(void)
{
    return 0;
}

int main(void)
{
    f() = 1;
    return 0;
}
