/* error: too many arguments to prototyped function 'twice' */
static int twice(int x)
{
    return 2 * x;
}

int main(void)
{
    int r;
    r = twice(1, 2);
    return r;
}
