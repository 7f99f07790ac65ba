/* Included before every .ces file: CES programs use the C library without #include lines, as
   the paper's listings do. */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
