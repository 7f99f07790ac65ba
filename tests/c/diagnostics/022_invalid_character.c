/* error: invalid character '@' in the source */
int main(void)
{
    int x = 4;
    int y = x @ 2;
    return y;
}
