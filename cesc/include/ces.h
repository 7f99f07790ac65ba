/* Included before every .ces file: CES programs use the C library without #include lines, as
   the paper's listings do. */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>

/* Function approximators (Section 3.1): their families, element types and the control
   parameters of Table 1, as faconfigure and faset take them. */
enum { NEURONET, RADIALBASIS, POLYNOMIAL, LINEAR };
enum { FLOAT, PROBFLOAT, PROBINT, PROBCHAR, PROBBOOL };
enum { step_size, momentum, params_init_range, min_gradient, max_gradient, learning_flag };
