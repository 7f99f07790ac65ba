/* error: #endif without a matching #if */
#define FEATURE 1

int main(void)
{
    return FEATURE;
}
#endif
