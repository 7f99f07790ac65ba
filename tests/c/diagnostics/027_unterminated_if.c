/* error: unterminated #if: the #ifdef below has no matching #endif */
#define DEBUG 1

#ifdef DEBUG
int debug_level = 2;

int main(void)
{
    return debug_level;
}
