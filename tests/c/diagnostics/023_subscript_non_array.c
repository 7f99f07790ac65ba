/* error: subscripted value is neither an array nor a pointer */
int main(void)
{
    int n = 10;
    int r;
    r = n[2];
    return r;
}
