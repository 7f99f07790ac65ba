/* nested structs: member access chains with . and ->, nested initializers, copies */
#include <stdio.h>

struct date {
    int year, month, day;
};

struct address {
    char city[16];
    int zip;
};

struct person {
    char name[16];
    struct date birth;
    struct address home;
    struct {
        int height_cm;
        int weight_kg;
    } body;
};

struct team {
    struct person lead;
    struct person members[2];
    int size;
};

static int age_on(const struct date *born, struct date today)
{
    int age = today.year - born->year;
    if (today.month < born->month || (today.month == born->month && today.day < born->day))
        age--;
    return age;
}

int main(void)
{
    struct date today = { 2024, 6, 15 };
    struct team t = {
        { "Ada", { 1990, 12, 10 }, { "London", 10001 }, { 170, 60 } },
        { { "Bo", { 1985, 6, 15 }, { "Oslo", 150 }, { 182, 80 } },
          { "Cy", { 2000, 6, 16 }, { "Lima", 15001 }, { 160, 55 } } },
        3
    };
    struct person *pp = &t.members[1];
    struct team copy;
    int i;

    printf("lead %s born %d-%02d-%02d in %s age %d\n", t.lead.name, t.lead.birth.year,
           t.lead.birth.month, t.lead.birth.day, t.lead.home.city, age_on(&t.lead.birth, today));
    for (i = 0; i < 2; i++)
        printf("member %s zip %05d height %d age %d\n", t.members[i].name, t.members[i].home.zip,
               t.members[i].body.height_cm, age_on(&t.members[i].birth, today));
    pp->body.weight_kg += 5;
    pp->birth.day--;
    (*pp).home.zip = 99;
    printf("Cy now weight %d, age %d, zip %d\n", t.members[1].body.weight_kg, age_on(&pp->birth, today), t.members[1].home.zip);
    copy = t;
    copy.lead.home.city[0] = 'l';
    copy.members[0].birth.year = 1900;
    printf("orig city %s, copy city %s\n", t.lead.home.city, copy.lead.home.city);
    printf("orig year %d, copy year %d, size %d\n", t.members[0].birth.year, copy.members[0].birth.year, copy.size);
    printf("sizeof(struct date)=%d sizeof(struct person)=%d\n", (int)sizeof(struct date), (int)sizeof(struct person));
    return 0;
}
