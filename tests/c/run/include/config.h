/* configuration macros shared by the preprocessor tests */
#ifndef CES_CONFIG_H
#define CES_CONFIG_H

#define LEVEL 4
#define FEATURE_A
#define NAME "corpus"

#if LEVEL > 3
#define BIG_LEVEL 1
#else
#define BIG_LEVEL 0
#endif

#endif
