/* a chained hash table with calloc'd buckets and malloc'd entries; typedef'd pointer and array */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NBUCKETS 7

typedef char key_t16[16];
typedef struct entry {
    key_t16 key;
    int value;
    struct entry *next;
} Entry;
typedef Entry *EntryPtr;

static unsigned hash(const char *s)
{
    unsigned h = 5381;
    while (*s)
        h = h * 33u + (unsigned char)*s++;
    return h % NBUCKETS;
}

static void put(EntryPtr *buckets, const char *key, int value)
{
    unsigned h = hash(key);
    EntryPtr e;
    for (e = buckets[h]; e; e = e->next)
        if (strcmp(e->key, key) == 0) {
            e->value = value;
            return;
        }
    e = malloc(sizeof *e);
    strcpy(e->key, key);
    e->value = value;
    e->next = buckets[h];
    buckets[h] = e;
}

static int get(EntryPtr *buckets, const char *key, int *out)
{
    EntryPtr e;
    for (e = buckets[hash(key)]; e != NULL; e = e->next)
        if (!strcmp(e->key, key)) {
            *out = e->value;
            return 1;
        }
    return 0;
}

int main(void)
{
    EntryPtr *buckets = calloc(NBUCKETS, sizeof(EntryPtr));
    const char *words[] = { "apple", "banana", "cherry", "date", "elder", "fig", "grape", "apple", "fig", "kiwi" };
    int i, v;
    for (i = 0; i < 10; i++) {
        int old = 0;
        get(buckets, words[i], &old);
        put(buckets, words[i], old + i);
    }
    for (i = 0; i < NBUCKETS; i++) {
        EntryPtr e;
        printf("bucket %d:", i);
        for (e = buckets[i]; e; e = e->next)
            printf(" %s=%d", e->key, e->value);
        printf("\n");
    }
    i = get(buckets, "fig", &v);
    printf("get fig: %d -> %d; ", i, v);
    i = get(buckets, "plum", &v);
    printf("get plum: %d\n", i);
    for (i = 0; i < NBUCKETS; i++)
        while (buckets[i]) {
            EntryPtr next = buckets[i]->next;
            free(buckets[i]);
            buckets[i] = next;
        }
    free(buckets);
    printf("sizeof(key_t16)=%d\n", (int)sizeof(key_t16));
    exit(EXIT_SUCCESS);
}
