/* error: missing semicolon after a declaration (expected ';' before 'return') */
int main(void)
{
    int x = 5
    return x;
}
