/* test_opt.c: the option tables and their parser (ui/cli/opt.c).
 *
 *  - every command's table is consistent (kinds fit their fields, names
 *    unique with the scenario keys, each default shown in help read back
 *    by its own option into the same value);
 *  - each kind reads what it should and refuses the rest with the message
 *    the documentation promises, on a table of this test's own;
 *  - the parse: help asked for, options after operands, repeated options
 *    (the last wins), a missing argument, an unknown option, "given";
 *  - outputs that name one file twice, or an input, are refused;
 *  - help lines fit 79 columns and carry the defaults.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../ui/cli/opt.h"
#include "../ui/commands.h"
#include "testlib.h"

typedef struct sample {
    bool flag;
    unsigned small;
    uint64_t big;
    size_t count;
    double real;
    int word;
    double list[4];
    size_t n_list;
    double tuple[3];
    double pa;
    double pas[3];
    size_t n_pa;
    uint64_t seed;
    const char *out, *out2, *in;
} sample;

static const rwy_opt sample_opts[] = {
    { .name = "flag", .short_name = 'f', .kind = RWY_OPT_FLAG, RWY_AT(sample, flag),
      .help = "a flag" },
    { .name = "small", .kind = RWY_OPT_UINT, RWY_AT(sample, small), .min = 2, .max = 9,
      .help = "an unsigned" },
    { .name = "big", .kind = RWY_OPT_UINT, RWY_AT(sample, big), .min = 0,
      .max = UINT64_MAX, .help = "a u64" },
    { .name = "count", .kind = RWY_OPT_UINT, RWY_AT(sample, count), .min = 1, .max = 100,
      .help = "a size" },
    { .name = "real", .kind = RWY_OPT_REAL, RWY_AT(sample, real), .unit = "s",
      .range = { 0, 5, true, false }, .help = "a real" },
    { .name = "word", .kind = RWY_OPT_ENUM, RWY_AT(sample, word),
      .words = RWY_WORDS("alpha", "beta", "gamma"), .help = "an enum" },
    { .name = "edges", .kind = RWY_OPT_LIST, RWY_LIST_AT(sample, list, n_list),
      .range = { 0, 100 }, .min_n = 2, .ascending = true, .what = "band edges",
      .help = "a counted list" },
    { .name = "xyz", .kind = RWY_OPT_LIST, RWY_AT(sample, tuple), .arg = "X,Y,Z",
      .ranges = (const rwy_range[]){ { .lo = 0, .hi = 1 }, { .lo = 0, .hi = 2 },
                                     { .lo = 0, .hi = 3 } },
      .help = "a tuple" },
    { .name = "pa", .kind = RWY_OPT_KEY, RWY_AT(sample, pa), .help = NULL },
    { .name = "pas", .kind = RWY_OPT_LIST, RWY_LIST_AT(sample, pas, n_pa), .key = "pa",
      .help = "P_A values" },
    { .name = "seed", .kind = RWY_OPT_KEY, RWY_AT(sample, seed), .help = "a seed" },
    { .name = "out", .short_name = 'o', .kind = RWY_OPT_PATH, RWY_AT(sample, out),
      .io = RWY_IO_OUT | RWY_IO_STDIO_DEFAULT, .help = "an output" },
    { .name = "out2", .kind = RWY_OPT_PATH, RWY_AT(sample, out2),
      .io = RWY_IO_OUT | RWY_IO_FILE_ONLY, .help = "another output" },
    { .name = "in", .kind = RWY_OPT_PATH, RWY_AT(sample, in), .io = RWY_IO_IN,
      .help = "an input" },
};

static sample defaults(void)
{
    return (sample){ .small = 3, .count = 5, .real = 1, .list = { 1, 2 }, .n_list = 2,
                     .tuple = { 0.5, 1, 1.5 }, .pa = 1, .pas = { 1 }, .n_pa = 1, .seed = 7 };
}

/* Sets one option from text; checks success, or the message's start. */
static void expect_set(const char *name, const char *text, const char *want_err, sample *s)
{
    const rwy_opt *o = NULL;
    for (size_t i = 0; i < RWY_NOPTS(sample_opts); i++)
        if (strcmp(sample_opts[i].name, name) == 0)
            o = &sample_opts[i];
    char err[400] = "";
    int rc = rwy_opt_set(o, s, text, err, sizeof err);
    if (!want_err)
        CHECK(rc == 0, "--%s %s: accepted (%s)", name, text ? text : "", err);
    else
        CHECK(rc != 0 && strstr(err, want_err) == err, "--%s %s: '%s' should start '%s'",
              name, text ? text : "", err, want_err);
}

/* One value given to one option: accepted (want NULL), or refused with a
 * message starting with want. */
typedef struct kind_case {
    const char *name, *text, *want;
} kind_case;

static const kind_case kind_cases[] = {
    { "flag", "maybe", "'maybe' is not a truth value; allowed true|false" },
    { "small", "10", "'10' is not an integer in [2, 9]" },
    { "small", "-3", "'-3' is not an integer in [2, 9]" },
    { "small", "3.0", "'3.0' is not an integer" },
    { "big", "18446744073709551616", "'18446744073709551616' is not an integer" },
    { "real", "0", "'0' is out of range; allowed (0, 5] s" },
    { "real", "nan", "'nan' is not a number; allowed (0, 5] s" },
    { "real", "1e400", "'1e400' is not a number" },
    { "real", "2x", "'2x' is not a number" },
    { "word", "delta", "'delta' is not a word; allowed alpha|beta|gamma" },
    { "edges", "5", "'5': need at least two band edges" },
    { "edges", "1,2,3,4,5", "'1,2,3,4,5' has more than 4 values" },
    { "edges", "2,1", "'2,1': band edges must be ascending" },
    { "edges", "1,200", "200 is out of range; allowed [0, 100]" },
    { "edges", "1,x", "'x' is not a number" },
    { "xyz", "1,2", "'1,2' is not X,Y,Z (3 values: [0, 1], [0, 2], [0, 3])" },
    { "xyz", "1,2,3,4", "'1,2,3,4' is not X,Y,Z" },
    { "xyz", "1,2.5,3", "'1,2.5,3' is not X,Y,Z" },
    /* the model's own range and message, whoever takes the key */
    { "pa", "0", "0 is out of range; allowed (0, 1]" },
    { "pas", "1,0", "0 is out of range; allowed (0, 1]" },
    { "pas", "1.0000001", "1.0000001 is out of range; allowed (0, 1]" },
    { "seed", "-1", "'-1' is not an integer in [0, 18446744073709551615]" },
    { "out2", "-", "'-': needs a file, not standard output" },
    { "in", "", "'': an empty file name" },
};

static void test_kinds(void)
{
    /* refusals leave the field as it was */
    for (size_t i = 0; i < sizeof kind_cases / sizeof kind_cases[0]; i++) {
        const kind_case *k = &kind_cases[i];
        sample s = defaults(), before = s;
        expect_set(k->name, k->text, k->want, &s);
        CHECK(memcmp(&s, &before, sizeof s) == 0, "--%s %s: a refused value changes "
              "nothing", k->name, k->text);
    }
    sample s = defaults();
    expect_set("flag", NULL, NULL, &s);
    CHECK(s.flag, "a bare flag sets it");
    expect_set("flag", "off", NULL, &s);
    CHECK(!s.flag, "a file's 'off' clears it");
    expect_set("small", "9", NULL, &s);
    expect_set("big", "18446744073709551615", NULL, &s);
    expect_set("count", "100", NULL, &s);
    expect_set("real", "5", NULL, &s);
    expect_set("word", "gamma", NULL, &s);
    CHECK(s.small == 9 && s.big == UINT64_MAX && s.count == 100 && s.real == 5 &&
          s.word == 2, "integers of every width, a real at its closed bound, an "
          "enum's index");
    expect_set("edges", "0,10,20.5", NULL, &s);
    CHECK(s.n_list == 3 && s.list[2] == 20.5, "a counted list and its count");
    expect_set("xyz", "1,2,3", NULL, &s);
    CHECK(s.tuple[0] == 1 && s.tuple[2] == 3, "a tuple");
    expect_set("pa", "0.5", NULL, &s);
    expect_set("pas", "1,0.8,0.6", NULL, &s);
    CHECK(s.pa == 0.5 && s.n_pa == 3 && s.pas[1] == 0.8,
          "a model key in a plain double, and a list checked by it");
    expect_set("seed", "18446744073709551615", NULL, &s);
    CHECK(s.seed == UINT64_MAX, "the setup's seed key in a plain field");
}

/* Runs the parser over sample_opts on a copy of args (NULL-terminated),
 * stderr into a file; returns the status, the first line of stderr in
 * msg, and the copy as the parser left it in *argv (free with
 * free_args). */
static int parse(const char *const *args, sample *s, rwy_parsed *p, char *msg, size_t n,
                 char ***argv)
{
    int argc = 0;
    while (args[argc])
        argc++;
    char **av = calloc((size_t)argc + 1, sizeof *av);
    for (int i = 0; i < argc; i++)
        av[i] = strdup(args[i]);
    *argv = av;
    fflush(stderr);
    const char *path = tl_write_tmp("opt-stderr", "");
    int saved = dup(fileno(stderr));
    if (!freopen(path, "w", stderr))
        return -1;
    rwy_optset set = { sample_opts, RWY_NOPTS(sample_opts), s, sizeof *s };
    int rc = rwy_opt_parse(argc, av, &set, 1, NULL, p);
    if (rc == RWY_EXIT_OK)
        rc = rwy_parsed_check_paths(p, av[0], argc, av);
    fflush(stderr);
    dup2(saved, fileno(stderr));
    close(saved);
    FILE *f = fopen(path, "r");
    msg[0] = '\0';
    if (f) {
        if (!fgets(msg, (int)n, f))
            msg[0] = '\0';
        msg[strcspn(msg, "\n")] = '\0';
        fclose(f);
    }
    unlink(path);
    return rc;
}

static void free_args(char **av)
{
    for (char **a = av; *a; a++)
        free(*a);
    free(av);
}

/* The status of a parse of args, with its message in msg. */
static int parse_status(const char *const *args, char *msg, size_t n)
{
    sample s = defaults();
    rwy_parsed p;
    char **av;
    int rc = parse(args, &s, &p, msg, n, &av);
    free_args(av);
    return rc;
}

static void test_parse(void)
{
    sample s = defaults();
    rwy_parsed p;
    char msg[400], **av;
    const char *a1[] = { "t", "--small", "4", "op1", "-f", "--small=5", "op2", "--word",
                         "beta", NULL };
    int rc = parse(a1, &s, &p, msg, sizeof msg, &av);
    CHECK(rc == RWY_EXIT_OK, "a parse with operands between options (%s)", msg);
    CHECK(s.small == 5 && s.flag && s.word == 1, "the last of a repeated option wins");
    CHECK(p.first_operand == 7 && strcmp(av[7], "op1") == 0 && strcmp(av[8], "op2") == 0,
          "operands are moved to the end, in order");
    CHECK(rwy_parsed_given(&p, "small") && rwy_parsed_given(&p, "flag") &&
          !rwy_parsed_given(&p, "real"), "given records what was given");
    free_args(av);

    const char *a2[] = { "t", "--real", "9", "--help", NULL };
    CHECK(parse_status(a2, msg, sizeof msg) == RWY_EXIT_HELP && !msg[0],
          "--help wins over a bad value, silently");
    const char *a3[] = { "t", "--real", NULL };
    CHECK(parse_status(a3, msg, sizeof msg) == RWY_EXIT_USAGE &&
          strcmp(msg, "rwycap t: --real: needs an argument") == 0, "missing argument: '%s'", msg);
    const char *a4[] = { "t", "--bogus", NULL };
    CHECK(parse_status(a4, msg, sizeof msg) == RWY_EXIT_USAGE &&
          strstr(msg, "--bogus: unknown option") != NULL, "unknown option: '%s'", msg);
    const char *a5[] = { "t", "-z", NULL };
    CHECK(parse_status(a5, msg, sizeof msg) == RWY_EXIT_USAGE &&
          strstr(msg, "-z: unknown option") != NULL, "unknown short option: '%s'", msg);
    const char *a6[] = { "t", "--real", "0", NULL };
    CHECK(parse_status(a6, msg, sizeof msg) == RWY_EXIT_USAGE &&
          strcmp(msg, "rwycap t: --real: '0' is out of range; allowed (0, 5] s") == 0,
          "one line naming the option: '%s'", msg);

    /* outputs apart from each other and from the inputs */
    char path[256], other[256];
    snprintf(path, sizeof path, "%s", tl_write_tmp("opt-a", "x"));
    snprintf(other, sizeof other, "/tmp/./%s", strrchr(path, '/') + 1);
    const char *b1[] = { "t", "-o", path, "--out2", other, NULL };
    CHECK(parse_status(b1, msg, sizeof msg) == RWY_EXIT_USAGE &&
          strstr(msg, "also given to --out2") != NULL, "one file, two outputs: '%s'", msg);
    const char *b2[] = { "t", "-o", "/tmp/rwycap-no-such-dir-x/a.csv", "--out2",
                         "/tmp/rwycap-no-such-dir-x/a.csv", NULL };
    CHECK(parse_status(b2, msg, sizeof msg) == RWY_EXIT_USAGE,
          "the same new name twice: '%s'", msg);
    const char *b3[] = { "t", "--out2", path, "--in", path, NULL };
    CHECK(parse_status(b3, msg, sizeof msg) == RWY_EXIT_USAGE &&
          strstr(msg, "an output must not replace an input") != NULL, "output = input: '%s'",
          msg);
    const char *b4[] = { "t", "-o", path, path, NULL };
    CHECK(parse_status(b4, msg, sizeof msg) == RWY_EXIT_USAGE &&
          strstr(msg, "the same file as the input") != NULL, "output = operand: '%s'", msg);
    const char *b5[] = { "t", "-o", "/dev/null", "--out2", "/dev/null", NULL };
    CHECK(parse_status(b5, msg, sizeof msg) == RWY_EXIT_OK,
          "a device may take two outputs: '%s'", msg);
    const char *b6[] = { "t", "-o", "-", "--in", "-", NULL };
    CHECK(parse_status(b6, msg, sizeof msg) == RWY_EXIT_OK,
          "standard output and standard input are not one file: '%s'", msg);
    const char *b7[] = { "t", "--out2", "/tmp/rwycap-distinct-1", "-o",
                         "/tmp/rwycap-distinct-2", NULL };
    CHECK(parse_status(b7, msg, sizeof msg) == RWY_EXIT_OK, "two new names: '%s'", msg);
    unlink(path);
}

static void test_help(void)
{
    sample s = defaults();
    rwy_optset set = { sample_opts, RWY_NOPTS(sample_opts), &s, sizeof s };
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    rwy_opt_help(f, &set);
    fclose(f);
    CHECK(strstr(text, "--real X") && strstr(text, "a real (default: 1 s)"),
          "a real's default with its unit");
    CHECK(strstr(text, "--word alpha|beta|gamma") && strstr(text, "(default: alpha)"),
          "an enum's words and default");
    CHECK(strstr(text, "(default: 1,2)") && strstr(text, "(default: 0.5,1,1.5)"),
          "lists' defaults");
    CHECK(strstr(text, "--pa X                    link availability (stationary up "
                       "fraction)\n                            (default: 1)\n"),
          "a model key's own help, wrapped under itself");
    CHECK(strstr(text, "-o, --out FILE") == NULL && strstr(text, "-o, --out X"),
          "a short name");
    CHECK(strstr(text, "an output (default: standard output)"), "standard output by default");
    for (char *l = text; *l;) {
        size_t n = strcspn(l, "\n");
        CHECK(n <= 79, "a help line of %zu columns", n);
        l += n + (l[n] == '\n');
    }
    free(text);
    char err[400];
    rwy_optset check = set;
    CHECK(rwy_opt_check(&check, 1, err, sizeof err) == 0, "the test's table checks: %s", err);
}

static void test_commands(void)
{
    for (size_t i = 0; i < rwy_n_commands; i++) {
        char err[512] = "";
        CHECK(rwy_cmd_check(rwy_commands[i], err, sizeof err) == 0, "%s", err);
    }
    /* a table with a fault is caught: a default its own range refuses */
    static const rwy_opt bad[] = {
        { .name = "x", .kind = RWY_OPT_REAL, RWY_AT(sample, real), .range = { 2, 3 },
          .help = "x" },
    };
    sample s = defaults();
    rwy_optset set = { bad, 1, &s, sizeof s };
    char err[400];
    CHECK(rwy_opt_check(&set, 1, err, sizeof err) != 0 && strstr(err, "is refused"),
          "a default out of its range is caught (%s)", err);
    static const rwy_opt twice[] = {
        { .name = "x", .kind = RWY_OPT_FLAG, RWY_AT(sample, flag), .help = "x" },
        { .name = "x", .kind = RWY_OPT_FLAG, RWY_AT(sample, flag), .help = "x" },
    };
    rwy_optset set2 = { twice, 2, &s, sizeof s };
    CHECK(rwy_opt_check(&set2, 1, err, sizeof err) != 0, "a name twice is caught");
    static const rwy_opt wrong[] = {
        { .name = "x", .kind = RWY_OPT_REAL, RWY_AT(sample, small), .help = "x" },
    };
    rwy_optset set3 = { wrong, 1, &s, sizeof s };
    CHECK(rwy_opt_check(&set3, 1, err, sizeof err) != 0, "a real on an unsigned is caught");
}

int main(void)
{
    test_kinds();
    test_parse();
    test_help();
    test_commands();
    return tl_done();
}
