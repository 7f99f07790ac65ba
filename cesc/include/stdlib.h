/* stdlib.h as cesc provides it: implemented by ces_runtime::libc. */
#ifndef __CES_STDLIB_H
#define __CES_STDLIB_H
#include <stddef.h>
#define EXIT_SUCCESS 0
#define EXIT_FAILURE 1
#define RAND_MAX 2147483647
void *malloc(size_t size);
void *calloc(size_t count, size_t size);
void *realloc(void *p, size_t size);
void free(void *p);
int abs(int x);
long labs(long x);
int atoi(const char *s);
long atol(const char *s);
double atof(const char *s);
long strtol(const char *s, char **end, int base);
double strtod(const char *s, char **end);
void exit(int status);
void abort(void);
int rand(void);
void srand(unsigned int seed);
#endif
