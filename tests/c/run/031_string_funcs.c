/* string.h: strlen strcpy strcat strcmp strncpy strchr memset memcpy */
#include <stdio.h>
#include <string.h>

static int sign(int x)
{
    return x < 0 ? -1 : x > 0 ? 1 : 0;
}

int main(void)
{
    char a[32];
    char b[32];
    char block[16];
    const char *found;
    int nums[5] = { 1, 2, 3, 4, 5 };
    int copy[5];
    int i;

    strcpy(a, "Hello");
    printf("a=%s len=%d\n", a, (int)strlen(a));
    strcat(a, ", ");
    strcat(a, "world");
    printf("a=%s len=%d\n", a, (int)strlen(a));
    printf("strlen(\"\") = %d\n", (int)strlen(""));
    printf("cmp: %d %d %d %d\n", sign(strcmp("abc", "abd")), sign(strcmp("abc", "abc")),
           sign(strcmp("b", "abc")), sign(strcmp("ab", "abc")));
    memset(b, 'x', sizeof b);
    strncpy(b, "abc", 5);
    printf("strncpy padded: %d %d %d %c\n", b[3], b[4], b[5] == 'x', b[5]);
    strncpy(b, "truncated", 4);
    b[4] = '\0';
    printf("strncpy truncated: %s\n", b);
    found = strchr(a, 'o');
    printf("strchr 'o' at %d: %s\n", (int)(found - a), found);
    found = strchr(found + 1, 'o');
    printf("next 'o' at %d\n", (int)(found - a));
    printf("strchr 'z' null: %d\n", strchr(a, 'z') == NULL);
    printf("strchr nul at %d\n", (int)(strchr(a, '\0') - a));
    memset(block, 0, sizeof block);
    memset(block, '#', 5);
    printf("block=%s len=%d\n", block, (int)strlen(block));
    memcpy(copy, nums, sizeof nums);
    copy[2] = 30;
    for (i = 0; i < 5; i++)
        printf("%d/%d ", nums[i], copy[i]);
    printf("\n");
    memcpy(a + 7, "WORLD", 5);
    printf("a=%s\n", a);
    {
        char words[4][10];
        int longest = 0;
        strcpy(words[0], "kiwi");
        strcpy(words[1], "banana");
        strcpy(words[2], "fig");
        strcpy(words[3], "cherry");
        for (i = 1; i < 4; i++)
            if (strlen(words[i]) > strlen(words[longest]))
                longest = i;
        printf("longest %s\n", words[longest]);
        for (i = 1; i < 4; i++)
            printf("%s vs %s: %d\n", words[0], words[i], sign(strcmp(words[0], words[i])));
    }
    return 0;
}
