/* #if/#ifdef/#ifndef/#elif/#else/#endif, defined(X), defined X, #if arithmetic */
#include <stdio.h>

#define VERSION 5
#define DEBUG
#define MODE 2

#if VERSION > 3 && !defined(LEGACY)
#define FEATURE_LEVEL 2
#elif VERSION > 1
#define FEATURE_LEVEL 1
#else
#define FEATURE_LEVEL 0
#endif

#if defined DEBUG && (MODE * 2 == 4)
#define TRACE 1
#else
#define TRACE 0
#endif

#ifndef BUFSIZE
#define BUFSIZE (VERSION << 2)
#endif

#if MODE == 1
static const char *mode_name = "one";
#elif MODE == 2
static const char *mode_name = "two";
#elif MODE == 3
static const char *mode_name = "three";
#else
static const char *mode_name = "other";
#endif

#if (VERSION % 2) && (VERSION / 2 == 2) || 0
#define ODD_FIVE 1
#endif

#if !defined(UNDEFINED_THING) && UNDEFINED_THING + 0 == 0
#define UNDEF_IS_ZERO 1
#else
#define UNDEF_IS_ZERO 0
#endif

int main(void)
{
    int checks = 0;
    printf("FEATURE_LEVEL=%d TRACE=%d BUFSIZE=%d mode=%s\n", FEATURE_LEVEL, TRACE, BUFSIZE, mode_name);
#ifdef ODD_FIVE
    printf("ODD_FIVE defined\n");
    checks++;
#endif
#ifndef DEBUG
    printf("no debug\n");
#else
    printf("debug on\n");
    checks++;
#endif
#if defined(DEBUG) && defined(MODE) && !defined(NOPE)
    printf("all three conditions\n");
    checks++;
#endif
#if 0
    printf("never compiled\n");
    this is not even C code
#endif
#if 1
    checks += 10;
#endif
    printf("UNDEF_IS_ZERO=%d\n", UNDEF_IS_ZERO);
#if VERSION >= 5
#if MODE > 1
    printf("nested: version >= 5 and mode > 1\n");
#else
    printf("nested: version >= 5 only\n");
#endif
#endif
#if (1 << 4) == 16 && 0x10 == 020 && -1 < 0 && 7 / 2 == 3 && 7 % 3 == 1
    printf("preprocessor arithmetic ok\n");
    checks++;
#endif
    printf("checks=%d\n", checks);
    return checks == 14 ? 0 : 1;
}
