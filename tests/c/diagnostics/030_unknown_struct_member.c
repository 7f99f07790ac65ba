/* error: struct has no member named 'z' */
struct vec {
    int x, y;
};

int main(void)
{
    struct vec v = { 1, 2 };
    v.z = 3;
    return v.x;
}
