/* globals with initializers: scalars, arrays, structs, strings, pointers into globals */
#include <stdio.h>

int counter = 42;
long big_global = -1234567890123L;
double ratio = 0.75;
unsigned mask = 0xFF00u;
char letter = 'Q';
int primes[6] = { 2, 3, 5, 7, 11, 13 };
int zeros[4];
int partial[5] = { 9, 8 };
char message[] = "global message";
const char *motto = "pointer to literal";
char names[3][6] = { "ann", "bob", "cy" };

struct config {
    int width;
    int height;
    const char *title;
    double scale;
};

struct config defaults = { 640, 480, "window", 1.5 };
struct config presets[2] = { { 800, 600, "svga", 1.0 }, { 1024, 768, "xga", 2.0 } };
/* Address constants in static initializers are not supported by cesc yet: set in main. */
int *primes_ptr;
struct config *current;
int uninit_scalar;

static void bump(void)
{
    counter++;
    primes[0] *= 10;
    defaults.width += 1;
}

int main(void)
{
    primes_ptr = &primes[2];
    current = &presets[1];
    int i;
    printf("counter=%d big=%ld ratio=%.2f mask=%#x letter=%c\n", counter, big_global, ratio, mask, letter);
    for (i = 0; i < 6; i++)
        printf("%d ", primes[i]);
    printf("| zeros %d %d %d %d | partial", zeros[0], zeros[1], zeros[2], zeros[3]);
    for (i = 0; i < 5; i++)
        printf(" %d", partial[i]);
    printf("\n%s / %s / %s %s %s\n", message, motto, names[0], names[1], names[2]);
    printf("defaults %dx%d %s %.1f\n", defaults.width, defaults.height, defaults.title, defaults.scale);
    for (i = 0; i < 2; i++)
        printf("preset %s %dx%d\n", presets[i].title, presets[i].width, presets[i].height);
    printf("*primes_ptr=%d current=%s uninit=%d\n", *primes_ptr, current->title, uninit_scalar);
    bump();
    bump();
    message[0] = 'G';
    current->width /= 2;
    printf("after: counter=%d primes[0]=%d width=%d message=%s preset1 width=%d\n",
           counter, primes[0], defaults.width, message, presets[1].width);
    return counter - 44;
}
