/* error: continue statement not within a loop */
int main(void)
{
    int x = 2;
    switch (x) {
    case 2:
        continue;
    }
    return x;
}
