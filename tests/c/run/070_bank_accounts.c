/* a mini bank: structs in an array, transfers with validation, cents as long, report */
#include <stdio.h>
#include <string.h>

#define MAX_ACCOUNTS 4

struct account {
    int id;
    char owner[12];
    long cents;
    int tx_count;
};

static struct account accounts[MAX_ACCOUNTS];
static int n_accounts;

static int open_account(const char *owner, long cents)
{
    struct account *a = &accounts[n_accounts];
    a->id = 1000 + n_accounts;
    strncpy(a->owner, owner, sizeof a->owner - 1);
    a->owner[sizeof a->owner - 1] = '\0';
    a->cents = cents;
    a->tx_count = 0;
    return n_accounts++;
}

static int transfer(int from, int to, long cents)
{
    if (from == to || cents <= 0)
        return -1;
    if (accounts[from].cents < cents)
        return -2;
    accounts[from].cents -= cents;
    accounts[to].cents += cents;
    accounts[from].tx_count++;
    accounts[to].tx_count++;
    return 0;
}

static void report(void)
{
    int i;
    long total = 0;
    for (i = 0; i < n_accounts; i++) {
        const struct account *a = &accounts[i];
        printf("%d %-11s %6ld.%02ld  tx=%d\n", a->id, a->owner, a->cents / 100, a->cents % 100, a->tx_count);
        total += a->cents;
    }
    printf("total %ld.%02ld\n", total / 100, total % 100);
}

int main(void)
{
    int a = open_account("alice", 10050);
    int b = open_account("bob", 2500);
    int c = open_account("a-very-long-name", 0);
    int failures = 0;
    report();
    printf("t1 %d\n", transfer(a, b, 3333));
    printf("t2 %d\n", transfer(b, c, 6000));
    printf("t3 %d\n", transfer(c, c, 1));
    printf("t4 %d\n", transfer(b, c, 5833));
    if (transfer(a, b, -5) != 0)
        failures++;
    if (transfer(c, a, 999999) != 0)
        failures++;
    report();
    printf("failures %d\n", failures);
    return failures == 2 ? 42 : 1;
}
