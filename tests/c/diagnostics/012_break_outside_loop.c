/* error: break statement not within a loop or switch */
int main(void)
{
    int x = 1;
    if (x)
        break;
    return x;
}
