/* error: redefinition of variable 'count' in the same scope */
int main(void)
{
    int count = 1;
    int other = 2;
    int count = 3;
    return count + other;
}
