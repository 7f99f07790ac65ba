/* error: unary '*' applied to an int, which is not a pointer */
int main(void)
{
    int x = 3;
    int y;
    y = *x;
    return y;
}
