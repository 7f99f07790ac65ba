/* error: redefinition of function 'helper' */
static int helper(int x)
{
    return x + 1;
}

static int helper(int x)
{
    return x + 2;
}

int main(void) { return helper(0); }
