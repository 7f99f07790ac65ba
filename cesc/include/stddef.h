/* stddef.h as cesc provides it (LP64, like gcc on x86-64). */
#ifndef __CES_STDDEF_H
#define __CES_STDDEF_H
typedef unsigned long size_t;
typedef long ptrdiff_t;
#define NULL ((void *)0)
#endif
