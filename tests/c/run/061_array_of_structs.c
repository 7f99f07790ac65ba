/* arrays of structs: initialization, search, aggregate, sort by field, pointer walk */
#include <stdio.h>
#include <string.h>

struct student {
    char name[12];
    int grade;
    double gpa;
};

static struct student roster[] = {
    { "mia", 3, 3.5 },
    { "leo", 2, 3.9 },
    { "ava", 3, 2.75 },
    { "max", 1, 3.25 },
    { "zoe", 2, 3.0 },
};

#define COUNT ((int)(sizeof roster / sizeof roster[0]))

static int find(const char *name)
{
    int i;
    for (i = 0; i < COUNT; i++)
        if (strcmp(roster[i].name, name) == 0)
            return i;
    return -1;
}

int main(void)
{
    int i, j;
    double sum = 0.0;
    struct student *p;
    int per_grade[4] = { 0 };

    for (i = 0; i < COUNT; i++) {
        sum += roster[i].gpa;
        per_grade[roster[i].grade]++;
    }
    printf("count %d, average gpa %.3f\n", COUNT, sum / COUNT);
    for (i = 1; i <= 3; i++)
        printf("grade %d: %d students\n", i, per_grade[i]);
    printf("find ava %d, find bob %d\n", find("ava"), find("bob"));
    for (i = 1; i < COUNT; i++) {
        struct student key = roster[i];
        j = i - 1;
        while (j >= 0 && roster[j].gpa < key.gpa) {
            roster[j + 1] = roster[j];
            j--;
        }
        roster[j + 1] = key;
    }
    for (p = roster; p < roster + COUNT; p++)
        printf("%-4s grade %d gpa %.2f\n", p->name, p->grade, p->gpa);
    roster[find("max")].grade++;
    p = &roster[find("max")];
    p->gpa += 0.5;
    printf("max now grade %d gpa %.2f\n", p->grade, roster[find("max")].gpa);
    return 0;
}
