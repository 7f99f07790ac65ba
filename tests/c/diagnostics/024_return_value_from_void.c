/* error: 'return' with a value in a function returning void */
static void reset(int *p)
{
    *p = 0;
    return 1;
}

int main(void)
{
    int x = 3;
    reset(&x);
    return x;
}
