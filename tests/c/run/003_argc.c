/* int main(int argc, char **argv): print argc only and derive values from it */
#include <stdio.h>

int main(int argc, char **argv)
{
    int i;
    int n = 0;
    printf("argc = %d\n", argc);
    for (i = 0; i < argc; i++) {
        if (argv[i] != NULL)
            n++;
    }
    printf("non-null argv entries: %d\n", n);
    printf("argv[argc] is %s\n", argv[argc] == NULL ? "NULL" : "not NULL");
    printf("argc squared %d, argc parity %s\n", argc * argc, argc % 2 ? "odd" : "even");
    for (i = 0; i < 3 + argc; i++)
        printf("%d ", i * argc);
    printf("\n");
    return argc > 5 ? 1 : 0;
}
