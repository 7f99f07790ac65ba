/* singly linked list built with malloc: push, append, reverse, remove, free */
#include <stdio.h>
#include <stdlib.h>

struct node {
    int value;
    struct node *next;
};

static struct node *push(struct node *head, int v)
{
    struct node *n = malloc(sizeof(struct node));
    n->value = v;
    n->next = head;
    return n;
}

static struct node *append(struct node *head, int v)
{
    struct node *n = malloc(sizeof *n);
    struct node *p;
    n->value = v;
    n->next = NULL;
    if (head == NULL)
        return n;
    for (p = head; p->next != NULL; p = p->next)
        ;
    p->next = n;
    return head;
}

static struct node *reverse(struct node *head)
{
    struct node *prev = NULL;
    while (head) {
        struct node *next = head->next;
        head->next = prev;
        prev = head;
        head = next;
    }
    return prev;
}

static struct node *remove_value(struct node *head, int v)
{
    struct node **link = &head;
    while (*link) {
        if ((*link)->value == v) {
            struct node *dead = *link;
            *link = dead->next;
            free(dead);
        } else {
            link = &(*link)->next;
        }
    }
    return head;
}

static void print_list(const char *label, const struct node *p)
{
    int count = 0;
    printf("%s:", label);
    for (; p; p = p->next, count++)
        printf(" %d", p->value);
    printf(" (%d nodes)\n", count);
}

int main(void)
{
    struct node *list = NULL;
    int i;
    for (i = 1; i <= 5; i++)
        list = push(list, i * 10);
    print_list("pushed", list);
    for (i = 0; i < 3; i++)
        list = append(list, i % 2 ? 20 : 7);
    print_list("appended", list);
    list = reverse(list);
    print_list("reversed", list);
    list = remove_value(list, 20);
    print_list("removed 20", list);
    list = remove_value(list, 99);
    print_list("removed 99", list);
    while (list) {
        struct node *next = list->next;
        free(list);
        list = next;
    }
    print_list("freed", list);
    return 0;
}
