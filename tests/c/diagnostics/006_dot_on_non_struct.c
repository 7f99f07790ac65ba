/* error: member access with '.' on an int, which is not a struct */
int main(void)
{
    int value = 5;
    int r;
    r = value.field;
    return r;
}
