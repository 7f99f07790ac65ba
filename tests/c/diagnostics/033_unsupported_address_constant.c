/* unsupported: an address constant in a static initializer */
int primes[4] = { 2, 3, 5, 7 };
int *second =
    &primes[1];
int main(void) { return *second; }
