/* K&R style main() with implicit int return type, simple loops and arithmetic */
#include <stdio.h>

int square(int x)
{
    return x * x;
}

main()
{
    int i;
    int acc = 0;
    for (i = 1; i <= 6; i++) {
        acc += square(i);
        printf("i=%d square=%d acc=%d\n", i, square(i), acc);
    }
    i = 0;
    while (acc > 10) {
        acc /= 3;
        i++;
        printf("step %d acc %d\n", i, acc);
    }
    if (acc == 3)
        printf("acc is three\n");
    else
        printf("acc is %d\n", acc);
    return 0;
}
