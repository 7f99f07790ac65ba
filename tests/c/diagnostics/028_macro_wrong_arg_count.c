/* error: function-like macro ADD invoked with the wrong number of arguments */
#define ADD(a, b) ((a) + (b))

int main(void)
{
    int r;
    r = ADD(1, 2, 3);
    return r;
}
