/* error: unbalanced parenthesis in an expression */
int main(void)
{
    int a = 1, b = 2;
    int c = (a + (b * 3);
    return c;
}
