/* CRC-32 (IEEE, reflected, bitwise) on unsigned ints, plus Adler-32 and a simple sum */
#include <stdio.h>
#include <string.h>

static unsigned crc32(const unsigned char *buf, unsigned long len)
{
    unsigned crc = 0xFFFFFFFFu;
    unsigned long i;
    int k;
    for (i = 0; i < len; i++) {
        crc ^= buf[i];
        for (k = 0; k < 8; k++) {
            if (crc & 1u)
                crc = (crc >> 1) ^ 0xEDB88320u;
            else
                crc >>= 1;
        }
    }
    return ~crc;
}

static unsigned adler32(const unsigned char *buf, unsigned long len)
{
    unsigned a = 1, b = 0;
    unsigned long i;
    for (i = 0; i < len; i++) {
        a = (a + buf[i]) % 65521u;
        b = (b + a) % 65521u;
    }
    return (b << 16) | a;
}

int main(void)
{
    const char *inputs[] = { "", "a", "abc", "123456789", "The quick brown fox jumps over the lazy dog" };
    unsigned char bytes[256];
    int i;
    unsigned char sum = 0;
    for (i = 0; i < 5; i++) {
        const unsigned char *p = (const unsigned char *)inputs[i];
        unsigned long n = strlen(inputs[i]);
        printf("crc32(\"%s\") = %08x, adler32 = %08x\n", inputs[i], crc32(p, n), adler32(p, n));
    }
    for (i = 0; i < 256; i++) {
        bytes[i] = (unsigned char)(i * 7 + 3);
        sum += bytes[i];
    }
    printf("crc32(bytes) = %08X\n", crc32(bytes, 256));
    printf("byte sum = %u\n", sum);
    return crc32((const unsigned char *)"123456789", 9) == 0xCBF43926u ? 0 : 1;
}
