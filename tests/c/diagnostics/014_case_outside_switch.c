/* error: case label not within a switch statement */
int main(void)
{
    int x = 1;
    if (x) {
    case 1:
        x = 2;
    }
    return x;
}
