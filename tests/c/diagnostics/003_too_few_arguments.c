/* error: too few arguments to prototyped function 'add' */
int add(int a, int b)
{
    return a + b;
}

int main(void)
{
    int r = 0;
    r = add(1);
    return r;
}
