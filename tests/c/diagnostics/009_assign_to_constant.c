/* error: assignment to a non-lvalue (an integer constant) */
int main(void)
{
    int x = 1;
    3 = x;
    return x;
}
