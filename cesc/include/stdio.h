/* stdio.h as cesc provides it: implemented by ces_runtime::libc. */
#ifndef __CES_STDIO_H
#define __CES_STDIO_H
#include <stddef.h>
typedef struct FILE FILE;
#define EOF (-1)
FILE *stdin(void);
FILE *stdout(void);
FILE *stderr(void);
/* C lets these be macros; here they call the runtime's accessors. */
#define stdin stdin()
#define stdout stdout()
#define stderr stderr()
int printf(const char *format, ...);
int fprintf(FILE *stream, const char *format, ...);
int sprintf(char *buffer, const char *format, ...);
int snprintf(char *buffer, size_t size, const char *format, ...);
int puts(const char *s);
int putchar(int c);
int fputs(const char *s, FILE *stream);
int fputc(int c, FILE *stream);
int putc(int c, FILE *stream);
int getchar(void);
int fgetc(FILE *stream);
int getc(FILE *stream);
char *fgets(char *s, int size, FILE *stream);
int fflush(FILE *stream);
#endif
