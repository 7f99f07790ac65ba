/* ctype.h as cesc provides it ("C" locale): implemented by ces_runtime::libc. */
#ifndef __CES_CTYPE_H
#define __CES_CTYPE_H
int isdigit(int c);
int isalpha(int c);
int isalnum(int c);
int isspace(int c);
int isupper(int c);
int islower(int c);
int isprint(int c);
int ispunct(int c);
int isxdigit(int c);
int toupper(int c);
int tolower(int c);
#endif
