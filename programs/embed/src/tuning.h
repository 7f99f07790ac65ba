/* The wall keeper's constants, shared by the CES program and (by hand) its Rust tests. */
#define TARGET_CM 60.0        /* distance to keep from the wall ahead */
#define GAIN 0.8              /* cm/s of speed per cm of distance error */
#define MAX_SPEED_CM_S 40.0
#define SONAR_VARIANCE 16.0   /* cm^2: a 4 cm standard deviation per reading */
