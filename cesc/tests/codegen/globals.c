/* Globals with initializers, a static local and functions that update them: program state. */
#include <stdio.h>

struct config {
    int width;
    const char *title;
};

int counter = 42;
unsigned mask = 0xFF00u;
int primes[4] = { 2, 3, 5, 7 };
char message[] = "hello";
struct config defaults = { 640, "window" };
int *cursor;

static int next_id(void)
{
    static int id = 100;
    return id++;
}

static void bump(void)
{
    counter++;
    primes[0] *= 10;
    defaults.width += 1;
}

int main(void)
{
    cursor = &primes[2];
    bump();
    message[0] = 'J';
    printf("%d %#x %d %s %s %d\n", counter, mask, primes[0], message, defaults.title, *cursor);
    next_id();
    printf("next id %d\n", next_id());
    return counter - 43;
}
