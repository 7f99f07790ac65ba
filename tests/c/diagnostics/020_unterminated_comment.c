/* error: unterminated block comment at end of file */
int main(void)
{
    int x = 1;
    return x;
}
/* this comment is never closed
int unused;
