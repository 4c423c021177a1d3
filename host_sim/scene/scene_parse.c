/*
 * scene_parse.c - scene files and samples files (docs/scene-format.md).
 *
 * A line is split into words; the first word selects a handler from the
 * `statements` table. The lighting statements pick their parameter from a
 * second table (struct param) that also gives the count of numbers it
 * takes; for `model`, `material` and `light` its rows, their ranges and
 * fields come from the library's table of parameters
 * (fixlight/fxl_params.h), so a new lighting parameter is a row there.
 *
 * Range policy: a number with |x| >= 32768 is REJECTED with an error, not
 * saturated: such a value cannot be represented in the library's Q16.16
 * format, and silently clamping a scene value would make the lit result
 * differ from what the file says without telling anyone. (Only derived
 * quantities the library computes itself, e.g. x/w of a light position
 * with a tiny w, are left to the library, which saturates them.)
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fixlight/fxl_params.h"
#include "scene/scene_params.h"
#include "scene/scene_parse.h"
#include "util/mat4d.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define Q16_LIMIT 32768.0

/* Nonzero when v becomes 0 in Q16.16 with scene_fixed()'s rounding (to
 * nearest, ties away from zero). Kept here, not calling scene_fixed(), so
 * the parser links without the library. */
static int q16_is_zero(double v)
{
    return round(v * 65536.0) == 0.0;
}

/* ---- messages ---------------------------------------------------------- */

static void vput(char *err, size_t errlen, const char *prefix,
                 const char *fmt, va_list ap)
{
    size_t n;
    int k;

    if (err == NULL || errlen == 0)
        return;
    k = snprintf(err, errlen, "%s", prefix);
    n = k < 0 ? 0 : (size_t)k;
    if (n < errlen)
        vsnprintf(err + n, errlen - n, fmt, ap);
}

static void put(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;

    va_start(ap, fmt);
    vput(err, errlen, "", fmt, ap);
    va_end(ap);
}

/* ---- lines and words --------------------------------------------------- */

typedef struct {
    FILE *f;
    const char *name;
    unsigned long line;
    char *buf;
    size_t cap;
    char *raw;        /* the line before it was split (mesh obj "PATH") */
    size_t rawcap;
    char **word;
    size_t nword, wcap;
    char *err;
    size_t errlen;
} reader;

static int fail(reader *r, const char *fmt, ...)
{
    char prefix[300];
    va_list ap;

    snprintf(prefix, sizeof prefix, "%s:%lu: ", r->name, r->line);
    va_start(ap, fmt);
    vput(r->err, r->errlen, prefix, fmt, ap);
    va_end(ap);
    return -1;
}

static int is_blank(char ch)
{
    /* spaces and tabs separate words; a CR (CRLF files) counts as space */
    return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n';
}

/* Reads the next line with at least one word. Returns 1 with r->word and
 * r->nword set, 0 at end of file, -1 on an error (message set). */
static int next_line(reader *r)
{
    for (;;) {
        ssize_t len;
        char *p, *hash;

        errno = 0;
        len = getline(&r->buf, &r->cap, r->f);
        if (len < 0) {
            if (ferror(r->f)) {
                put(r->err, r->errlen, "%s: cannot read: %s", r->name,
                    strerror(errno ? errno : EIO));
                return -1;
            }
            return 0;
        }
        r->line++;
        /* a UTF-8 byte-order mark (some editors write one) is not part of
         * the first statement */
        if (r->line == 1 && len >= 3 && memcmp(r->buf, "\xEF\xBB\xBF", 3) == 0) {
            len -= 3;
            memmove(r->buf, r->buf + 3, (size_t)len + 1);
        }
        /* text has no NUL byte; read as a string, the rest of the line
         * would be lost without a word (a binary or UTF-16 file) */
        if (memchr(r->buf, '\0', (size_t)len) != NULL)
            return fail(r, "NUL byte in the line");
        hash = memchr(r->buf, '#', (size_t)len);
        if (hash != NULL)
            *hash = '\0';
        if (strlen(r->buf) + 1 > r->rawcap) {
            size_t ncap = strlen(r->buf) + 1;
            char *nr = realloc(r->raw, ncap);
            if (nr == NULL) {
                fail(r, "out of memory");
                return -1;
            }
            r->raw = nr;
            r->rawcap = ncap;
        }
        memcpy(r->raw, r->buf, strlen(r->buf) + 1);
        r->nword = 0;
        p = r->buf;
        for (;;) {
            while (*p != '\0' && is_blank(*p))
                p++;
            if (*p == '\0')
                break;
            if (r->nword == r->wcap) {
                size_t ncap = r->wcap ? 2 * r->wcap : 16;
                char **nw = realloc(r->word, ncap * sizeof *nw);
                if (nw == NULL) {
                    fail(r, "out of memory");
                    return -1;
                }
                r->word = nw;
                r->wcap = ncap;
            }
            r->word[r->nword++] = p;
            while (*p != '\0' && !is_blank(*p))
                p++;
            if (*p != '\0')
                *p++ = '\0';
        }
        if (r->nword > 0)
            return 1;
    }
}

static void reader_free(reader *r)
{
    free(r->buf);
    free(r->word);
    free(r->raw);
}

/* ---- numbers ----------------------------------------------------------- */

/* strtod's decimal syntax: [+-] (D+ [. D*] | . D+) [(e|E) [+-] D+] */
static int decimal_syntax(const char *s)
{
    int digits = 0;

    if (*s == '+' || *s == '-')
        s++;
    while (isdigit((unsigned char)*s)) {
        s++;
        digits++;
    }
    if (*s == '.') {
        s++;
        while (isdigit((unsigned char)*s)) {
            s++;
            digits++;
        }
    }
    if (digits == 0)
        return 0;
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-')
            s++;
        if (!isdigit((unsigned char)*s))
            return 0;
        while (isdigit((unsigned char)*s))
            s++;
    }
    return *s == '\0';
}

static int starts_nocase(const char *s, const char *prefix)
{
    for (; *prefix != '\0'; s++, prefix++)
        if (tolower((unsigned char)*s) != *prefix)
            return 0;
    return 1;
}

int scene_parse_number(const char *word, double *out, char *msg,
                       size_t msglen)
{
    const char *s = word;
    double v;

    if (!decimal_syntax(word)) {
        if (*s == '+' || *s == '-')
            s++;
        if (starts_nocase(s, "inf") || starts_nocase(s, "nan"))
            put(msg, msglen, "'%s' is not a finite number", word);
        else if (s[0] == '0' && (s[1] == 'x' || s[1] == 'X'))
            put(msg, msglen,
                "'%s' is not a decimal number (hex is not accepted)", word);
        else
            put(msg, msglen, "'%s' is not a number", word);
        return -1;
    }
    errno = 0;
    v = strtod(word, NULL);
    /* ERANGE on underflow (1e-999) is fine: the value is 0 or tiny, and
     * rounds to 0 in Q16.16 anyway. Overflow gives HUGE_VAL. */
    if (!isfinite(v)) {
        put(msg, msglen, "'%s' is not a finite number", word);
        return -1;
    }
    if (fabs(v) >= Q16_LIMIT) {
        put(msg, msglen,
            "value %s is beyond the Q16.16 range (|x| < 32768)", word);
        return -1;
    }
    *out = v;
    return 0;
}

/* ---- statement arguments ------------------------------------------------ */

typedef struct {
    reader *r;
    scene *sc;
    int own; /* the current object has a statement of its own */
    /* `shading` statements: the first one's mode, and the first line that
     * names another (an error once the file has several objects) */
    int shading_seen, shading_first;
    unsigned long shading_first_line, shading_other_line;
    int shading_other;
} ctx;

/* One parameter of a statement: `light N <word> ...`, `material <word>`. */
typedef struct call call;
typedef struct {
    const char *word;
    int nums; /* numbers it takes (0: nothing may follow; -1: words, which
                 its handler checks) */
    int (*set)(ctx *c, const call *a);
} param;

struct call {
    const char *what; /* the statement as written up to the parameter */
    const char *word; /* the parameter word */
    int target;       /* light number, or face bits (1 front, 2 back) */
    char **arg;       /* the words after the parameter, as written */
    int n;
    double v[4];      /* their values when the parameter takes numbers */
};

static void join_words(char *dst, size_t len, char **w, size_t n)
{
    size_t i, used = 0;

    dst[0] = '\0';
    for (i = 0; i < n && used < len; i++) {
        int k = snprintf(dst + used, len - used, "%s%s", i ? " " : "",
                         w[i]);
        if (k < 0)
            break;
        used += (size_t)k;
    }
}

static void list_params(char *dst, size_t len, const param *t, size_t nt)
{
    size_t i, used = 0;

    dst[0] = '\0';
    for (i = 0; i < nt && used < len; i++) {
        int k = snprintf(dst + used, len - used, "%s%s", i ? ", " : "",
                         t[i].word);
        if (k < 0)
            break;
        used += (size_t)k;
    }
}

/* w[0..nhead-1] is the statement up to the parameter, w[nhead] the
 * parameter word, the rest its arguments. `kind` names the table in the
 * "unknown ... parameter" message. */
static int run_param(ctx *c, const char *kind, const param *t, size_t nt,
                     int target, char **w, size_t nw, size_t nhead)
{
    char what[200], names[300];
    const param *p = NULL;
    call a;
    size_t i;

    list_params(names, sizeof names, t, nt);
    if (nw <= nhead) {
        join_words(what, sizeof what, w, nhead);
        return fail(c->r, "'%s' needs a parameter (%s)", what, names);
    }
    for (i = 0; i < nt; i++)
        if (strcmp(w[nhead], t[i].word) == 0)
            p = &t[i];
    if (p == NULL)
        return fail(c->r, "unknown %s parameter '%s' (expected %s)", kind,
                    w[nhead], names);
    join_words(what, sizeof what, w, nhead + 1);
    a.what = what;
    a.word = p->word;
    a.target = target;
    a.arg = w + nhead + 1;
    a.n = (int)(nw - nhead - 1);
    if (p->nums == 0 && a.n != 0)
        return fail(c->r, "'%s' takes no argument, got '%s'", what,
                    a.arg[0]);
    if (p->nums > 0) {
        if (a.n != p->nums)
            return fail(c->r, "'%s' needs %d number%s, got %d", what,
                        p->nums, p->nums == 1 ? "" : "s", a.n);
        for (i = 0; i < (size_t)a.n; i++) {
            char msg[SCENE_ERR_LEN];
            if (scene_parse_number(a.arg[i], &a.v[i], msg, sizeof msg) < 0)
                return fail(c->r, "%s: %s", what, msg);
        }
    }
    return p->set(c, &a);
}

#define NELEM(t) (sizeof(t) / sizeof((t)[0]))

static void copy(double *dst, const double *src, int n)
{
    int i;

    for (i = 0; i < n; i++)
        dst[i] = src[i];
}

/* ---- the lighting parameters ------------------------------------------- */

/* The model, material and light statements take their parameters from the
 * library's table (fixlight/fxl_params.h, as scene_params.h gives it to
 * host code): a statement row per table row (its word, how many numbers)
 * and one handler per table, which checks the values against the row's
 * range (the parser refuses what the setters would, with a message naming
 * the range) and stores them in the row's field of the scene. */

/* call.v holds a row's numbers */
#define NUMS_FIT(P, GL, W, F, N, K, ...) &&(N) * (K) <= 4
typedef char scene_parse_assert_rows_fit[1 FXL_LIGHT_PARAMS(NUMS_FIT) FXL_MATERIAL_PARAMS(NUMS_FIT)
                                             FXL_MODEL_PARAMS(NUMS_FIT) ? 1 : -1];

/* a's values against row p's range: 0, or -1 with "WORD VALUE is outside
 * LO..HI[ and not ALSO]", "WORD VALUE must be 0 or 1", or for factors
 * (GL's attenuation k0 k1 k2) the first negative one, or all of them when
 * they are all zero (also when they are once rounded to Q16.16). */
static int check_row(ctx *c, const call *a, const scene_param *p)
{
    char all[200];
    int i, zero = 1, zero_q16 = 1;

    if (p->range == FXL_PR_FACTORS) {
        for (i = 0; i < a->n; i++) {
            if (a->v[i] < 0.0)
                return fail(c->r, "%s factor k%d %s is negative (each factor must be >= 0)",
                            p->word, i, a->arg[i]);
            zero &= a->v[i] == 0.0;
            zero_q16 &= q16_is_zero(a->v[i]);
        }
        join_words(all, sizeof all, a->arg, (size_t)a->n);
        if (zero)
            return fail(c->r, "%s %s is all zero (at least one factor must be > 0)", p->word,
                        all);
        /* The library sees the values rounded to Q16.16, where anything
         * below 2^-17 is 0; it must not get all factors zero. */
        if (zero_q16)
            return fail(c->r,
                        "%s %s is all zero in Q16.16 (factors below 2^-17 round to 0)",
                        p->word, all);
        return 0;
    }
    for (i = 0; i < a->n; i++) {
        double v = a->v[i];
        if (p->range == FXL_PR_SPAN && !(v >= p->lo && v <= p->hi))
            return fail(c->r, "%s %s is outside %d..%d", p->word, a->arg[i], p->lo, p->hi);
        if (p->range == FXL_PR_SPAN_OR && !((v >= p->lo && v <= p->hi) || v == p->also))
            return fail(c->r, "%s %s is outside %d..%d and not %d", p->word, a->arg[i], p->lo,
                        p->hi, p->also);
        if (p->range == FXL_PR_BOOL && v != 0.0 && v != 1.0)
            return fail(c->r, "%s %s must be 0 or 1", p->word, a->arg[i]);
    }
    return 0;
}

/* a's checked values into row p's field of the scene struct at base (a
 * boolean as 0 or 1) */
static void store_row(void *base, const scene_param *p, const call *a)
{
    if (scene_param_is_int(p))
        *scene_param_int(base, p) = a->v[0] != 0.0;
    else
        copy(scene_param_doubles(base, p), a->v, scene_param_count(p));
}

/* The words of the CHOICE rows, for their ints lo and lo + 1: the table
 * has the ints (FXL_SINGLE_COLOR 0, FXL_SEPARATE_SPECULAR_COLOR 1), the
 * words are the scene format's. */
static const struct {
    const char *row;
    const char *word[2];
} choices[] = {
    {"color_control", {"single", "separate"}},
};

/* CHOICE row p: one word, stored as its int at base */
static int choice_row(ctx *c, const call *a, const scene_param *p, void *base)
{
    size_t i;
    int k;

    for (i = 0; i < NELEM(choices); i++) {
        const char *const *w = choices[i].word;
        if (strcmp(choices[i].row, p->word) != 0)
            continue;
        if (a->n != 1)
            return fail(c->r, "'%s' needs one word (%s or %s), got %d", a->what, w[0], w[1],
                        a->n);
        for (k = 0; k < 2; k++)
            if (strcmp(a->arg[0], w[k]) == 0) {
                *scene_param_int(base, p) = p->lo + k;
                return 0;
            }
        return fail(c->r, "%s '%s' must be %s or %s", p->word, a->arg[0], w[0], w[1]);
    }
    return fail(c->r, "'%s': the scene parser has no words for it", a->what);
}

/* ---- model ------------------------------------------------------------- */

static int model_row(ctx *c, const call *a)
{
    const scene_param *p = scene_param_find(&scene_model_params, a->word);

    if (p->range == FXL_PR_CHOICE)
        return choice_row(c, a, p, c->sc);
    if (check_row(c, a, p) < 0)
        return -1;
    store_row(c->sc, p, a);
    return 0;
}

/* a CHOICE row takes a word (nums -1: model_row checks it) */
#define MODEL_STATEMENT(P, GL, W, F, N, K, R, ...) {W, (R) == FXL_PR_CHOICE ? -1 : (N) * (K), model_row},
static const param model_params[] = {FXL_MODEL_PARAMS(MODEL_STATEMENT)};

static int st_model(ctx *c, char **w, size_t nw)
{
    return run_param(c, "model", model_params, NELEM(model_params), 0, w, nw,
                     1);
}

/* ---- material ---------------------------------------------------------- */

/* The optional side word after `material` / `color_material`: face bits
 * (1 front, 2 back, 3 both) in *face, words used in *used (0 or 1). */
static void side_word(const char *w, int *face, size_t *used)
{
    *used = 1;
    if (w != NULL && strcmp(w, "front") == 0)
        *face = 1;
    else if (w != NULL && strcmp(w, "back") == 0)
        *face = 2;
    else if (w != NULL && strcmp(w, "both") == 0)
        *face = 3;
    else {
        *face = 3;
        *used = 0;
    }
}

/* the faces in a->target's bits (1 front, 2 back) */
static int material_row(ctx *c, const call *a)
{
    const scene_param *p = scene_param_find(&scene_material_params, a->word);
    int i;

    if (check_row(c, a, p) < 0)
        return -1;
    for (i = 0; i < 2; i++)
        if (a->target & (1 << i))
            store_row(&c->sc->material[i], p, a);
    return 0;
}

/* not a row: the ambient and the diffuse row at once */
static int mat_ambient_and_diffuse(ctx *c, const call *a)
{
    call row = *a;

    row.word = "ambient";
    if (material_row(c, &row) < 0)
        return -1;
    row.word = "diffuse";
    return material_row(c, &row);
}

#define MATERIAL_STATEMENT(P, GL, W, F, N, K, ...) {W, (N) * (K), material_row},
static const param material_params[] = {
    FXL_MATERIAL_COLOR_PARAMS(MATERIAL_STATEMENT)
    {"ambient_and_diffuse", 4, mat_ambient_and_diffuse},
    FXL_MATERIAL_OTHER_PARAMS(MATERIAL_STATEMENT)
};

static int st_material(ctx *c, char **w, size_t nw)
{
    int face;
    size_t used;

    side_word(nw > 1 ? w[1] : NULL, &face, &used);
    return run_param(c, "material", material_params, NELEM(material_params),
                     face, w, nw, 1 + used);
}

/* ---- color_material (extension: glColorMaterial + glEnable) ------------ */

static int cm_set(ctx *c, const call *a, int mode)
{
    c->sc->color_material = mode;
    c->sc->color_material_face = a->target;
    return 0;
}

static int cm_ambient(ctx *c, const call *a)
{
    return cm_set(c, a, SCENE_CM_AMBIENT);
}

static int cm_diffuse(ctx *c, const call *a)
{
    return cm_set(c, a, SCENE_CM_DIFFUSE);
}

static int cm_ambient_and_diffuse(ctx *c, const call *a)
{
    return cm_set(c, a, SCENE_CM_AMBIENT_AND_DIFFUSE);
}

static int cm_specular(ctx *c, const call *a)
{
    return cm_set(c, a, SCENE_CM_SPECULAR);
}

static int cm_emission(ctx *c, const call *a)
{
    return cm_set(c, a, SCENE_CM_EMISSION);
}

static int cm_none(ctx *c, const call *a)
{
    (void)a;
    c->sc->color_material = SCENE_CM_NONE;
    c->sc->color_material_face = 3;
    return 0;
}

static const param color_material_params[] = {
    {"ambient", 0, cm_ambient},
    {"diffuse", 0, cm_diffuse},
    {"ambient_and_diffuse", 0, cm_ambient_and_diffuse},
    {"specular", 0, cm_specular},
    {"emission", 0, cm_emission},
    {"none", 0, cm_none}, /* glDisable(GL_COLOR_MATERIAL) */
};

static int st_color_material(ctx *c, char **w, size_t nw)
{
    int face;
    size_t used;

    side_word(nw > 1 ? w[1] : NULL, &face, &used);
    return run_param(c, "color_material", color_material_params,
                     NELEM(color_material_params), face, w, nw, 1 + used);
}

/* ---- light ------------------------------------------------------------- */

/* light a->target */
static int light_row(ctx *c, const call *a)
{
    const scene_param *p = scene_param_find(&scene_light_params, a->word);

    if (check_row(c, a, p) < 0)
        return -1;
    store_row(&c->sc->light[a->target], p, a);
    return 0;
}

#define LIGHT_STATEMENT(P, GL, W, F, N, K, ...) {W, (N) * (K), light_row},
static const param light_params[] = {FXL_LIGHT_PARAMS(LIGHT_STATEMENT)};

static int st_light(ctx *c, char **w, size_t nw)
{
    const char *s;
    long n;

    if (nw < 2)
        return fail(c->r, "'light' needs a light number 0..%d",
                    SCENE_MAX_LIGHTS - 1);
    for (s = w[1]; isdigit((unsigned char)*s); s++)
        ;
    if (*s != '\0' || s == w[1] || strlen(w[1]) > 6)
        return fail(c->r, "light number '%s' is not an integer 0..%d", w[1],
                    SCENE_MAX_LIGHTS - 1);
    n = strtol(w[1], NULL, 10);
    if (n >= SCENE_MAX_LIGHTS)
        return fail(c->r, "light number %s is outside 0..%d", w[1],
                    SCENE_MAX_LIGHTS - 1);
    if (run_param(c, "light", light_params, NELEM(light_params), (int)n, w,
                  nw, 2) < 0)
        return -1;
    c->sc->light[n].enabled = 1;
    return 0;
}

/* ---- render statements (docs/render-scene.md) ---------------------------- */

/* A number for an integer argument: as scene_parse_number(), but a finite
 * number beyond the Q16.16 range is returned as it is, so that int_range()
 * names the allowed integers ("image width 100000 is not an integer
 * 1..4096"); the Q16.16 limit is not the point for a count. */
static int int_number(const char *word, double *out, char *msg, size_t len)
{
    double v;

    if (scene_parse_number(word, out, msg, len) == 0)
        return 0;
    if (!decimal_syntax(word) || !isfinite(v = strtod(word, NULL)))
        return -1;
    *out = v;
    return 0;
}

/* w[first .. first + count - 1] as numbers (read by `number`) into out;
 * the statement must have exactly first + count words. */
static int words_exact(ctx *c, char **w, size_t nw, size_t first, int count, double *out,
                       int (*number)(const char *word, double *out, char *msg, size_t len))
{
    char what[200];
    int i;

    join_words(what, sizeof what, w, first);
    if (nw != first + (size_t)count)
        return fail(c->r, "'%s' needs %d number%s, got %lu", what, count,
                    count == 1 ? "" : "s", (unsigned long)(nw - first));
    for (i = 0; i < count; i++) {
        char msg[SCENE_ERR_LEN];
        if (number(w[first + (size_t)i], &out[i], msg, sizeof msg) < 0)
            return fail(c->r, "%s: %s", what, msg);
    }
    return 0;
}

static int nums_exact(ctx *c, char **w, size_t nw, size_t first, int count,
                      double *out)
{
    return words_exact(c, w, nw, first, count, out, scene_parse_number);
}

/* nums_exact() for integer arguments (int_number) */
static int ints_exact(ctx *c, char **w, size_t nw, size_t first, int count,
                      double *out)
{
    return words_exact(c, w, nw, first, count, out, int_number);
}

/* An integer lo..hi named `name` in messages. */
static int int_range(ctx *c, const char *name, const char *word, double v,
                     int lo, int hi, int *out)
{
    if (v != floor(v) || v < lo || v > hi)
        return fail(c->r, "%s %s is not an integer %d..%d", name, word, lo,
                    hi);
    *out = (int)v;
    return 0;
}

/* `NAME 0|1` */
static int st_flag(ctx *c, char **w, size_t nw, int *out)
{
    double v;

    if (ints_exact(c, w, nw, 1, 1, &v) < 0)
        return -1;
    if (v != 0.0 && v != 1.0)
        return fail(c->r, "%s %s must be 0 or 1", w[0], w[1]);
    *out = v != 0.0;
    return 0;
}

/* `NAME word` with the word from a list; *out gets its position. */
static int st_choice(ctx *c, char **w, size_t nw, const char *const *names,
                     int count, int *out)
{
    char list[200];
    size_t used = 0;
    int i;

    list[0] = '\0';
    for (i = 0; i < count && used < sizeof list; i++) {
        int k = snprintf(list + used, sizeof list - used, "%s%s",
                         i ? "|" : "", names[i]);
        if (k < 0)
            break;
        used += (size_t)k;
    }
    if (nw != 2)
        return fail(c->r, "'%s' needs one word (%s), got %lu", w[0], list,
                    (unsigned long)(nw - 1));
    for (i = 0; i < count; i++)
        if (strcmp(w[1], names[i]) == 0) {
            *out = i;
            return 0;
        }
    return fail(c->r, "%s '%s' must be %s", w[0], w[1], list);
}

static const struct {
    const char *word;
    int kind;
    int max_params; /* optional numbers after the kind */
    const char *usage;
} mesh_kinds[] = {
    {"sphere", SCENE_MESH_SPHERE, 3, "[RADIUS [SLICES STACKS]]"},
    {"hemisphere", SCENE_MESH_HEMISPHERE, 3, "[RADIUS [SLICES STACKS]]"},
    {"torus", SCENE_MESH_TORUS, 4, "[R r [MAJOR MINOR]]"},
    {"cube", SCENE_MESH_CUBE, 1, "[EDGE]"},
    {"plane", SCENE_MESH_PLANE, 2, "[SIZE [DIVISIONS]]"},
    {"wave", SCENE_MESH_WAVE, 4, "[SIZE [DIVISIONS [AMPLITUDE [WAVES]]]]"},
    {"obj", SCENE_MESH_OBJ, 0, "PATH"},
};

/* The OBJ path against the scene file's directory (unless absolute). */
static int resolve_path(ctx *c, const char *path, char *out, size_t len)
{
    const char *slash = strrchr(c->r->name, '/');
    int k;

    if (path[0] == '/' || slash == NULL)
        k = snprintf(out, len, "%s", path);
    else
        k = snprintf(out, len, "%.*s/%s", (int)(slash - c->r->name),
                     c->r->name, path);
    if (k < 0 || (size_t)k >= len)
        return fail(c->r, "OBJ path '%s' is too long", path);
    return 0;
}

static int st_mesh(ctx *c, char **w, size_t nw)
{
    scene_render *rd = &c->sc->render;
    double p[SCENE_MESH_PARAMS];
    size_t i, n;
    int k = -1, seg;
    char list[160] = "";

    for (i = 0; i < NELEM(mesh_kinds); i++) {
        size_t used = strlen(list);
        snprintf(list + used, sizeof list - used, "%s%s", i ? "|" : "",
                 mesh_kinds[i].word);
        if (nw > 1 && strcmp(w[1], mesh_kinds[i].word) == 0)
            k = (int)i;
    }
    if (nw < 2)
        return fail(c->r, "'mesh' needs a kind (%s)", list);
    if (k < 0)
        return fail(c->r, "unknown mesh kind '%s' (expected %s)", w[1], list);
    if (mesh_kinds[k].kind == SCENE_MESH_OBJ) {
        if (nw > 2 && w[2][0] == '"') {
            /* mesh obj "PATH": everything up to the next '"', spaces and
             * tabs included, read from the line as written */
            const char *q = c->r->raw + (w[2] - c->r->buf) + 1;
            const char *end = strchr(q, '"');
            char path[sizeof rd->obj_path];
            if (end == NULL)
                return fail(c->r, "'mesh obj': the quoted path has no closing '\"'");
            if (end == q)
                return fail(c->r, "'mesh obj': the quoted path is empty");
            if (strspn(end + 1, " \t\r\n") != strlen(end + 1))
                return fail(c->r, "'mesh obj': unexpected text after the quoted path");
            if ((size_t)(end - q) >= sizeof path)
                return fail(c->r, "OBJ path '%.*s' is too long", (int)(end - q), q);
            memcpy(path, q, (size_t)(end - q));
            path[end - q] = '\0';
            if (resolve_path(c, path, rd->obj_path, sizeof rd->obj_path) < 0)
                return -1;
        } else if (nw != 3) {
            return fail(c->r, "'mesh obj' needs one path, got %lu words "
                              "(a path with spaces goes in double quotes)",
                        (unsigned long)(nw - 2));
        } else if (resolve_path(c, w[2], rd->obj_path, sizeof rd->obj_path) < 0) {
            return -1;
        }
    } else {
        n = nw - 2;
        if (n > (size_t)mesh_kinds[k].max_params)
            return fail(c->r, "'mesh %s' takes at most %d numbers %s, got %lu",
                        w[1], mesh_kinds[k].max_params, mesh_kinds[k].usage,
                        (unsigned long)n);
        scene_mesh_defaults(mesh_kinds[k].kind, p);
        for (i = 0; i < n; i++) {
            char msg[SCENE_ERR_LEN];
            int kd = mesh_kinds[k].kind;
            /* the segment counts are integers (int_range below) */
            int count = ((kd == SCENE_MESH_SPHERE || kd == SCENE_MESH_HEMISPHERE) && i >= 1) ||
                        (kd == SCENE_MESH_TORUS && i >= 2) ||
                        ((kd == SCENE_MESH_PLANE || kd == SCENE_MESH_WAVE) && i == 1);
            if ((count ? int_number : scene_parse_number)(w[2 + i], &p[i], msg, sizeof msg) < 0)
                return fail(c->r, "mesh %s: %s", w[1], msg);
        }
        switch (mesh_kinds[k].kind) {
        case SCENE_MESH_SPHERE:
        case SCENE_MESH_HEMISPHERE:
            if (!(p[0] > 0.0))
                return fail(c->r, "mesh %s: radius %s must be > 0", w[1], w[2]);
            if (n == 2)
                return fail(c->r, "mesh %s: SLICES needs STACKS too", w[1]);
            if (int_range(c, "slices", n > 1 ? w[3] : "32", p[1], 3, 200, &seg) < 0 ||
                int_range(c, "stacks", n > 2 ? w[4] : "16", p[2], 2, 200, &seg) < 0)
                return -1;
            break;
        case SCENE_MESH_TORUS:
            if (n == 1 || n == 3)
                return fail(c->r, "mesh torus takes R r [MAJOR MINOR] (got %lu numbers)",
                            (unsigned long)n);
            if (!(p[0] > 0.0 && p[1] > 0.0))
                return fail(c->r, "mesh torus: radii must be > 0");
            if (int_range(c, "major segments", n > 2 ? w[4] : "48", p[2], 3, 200, &seg) < 0 ||
                int_range(c, "minor segments", n > 3 ? w[5] : "24", p[3], 3, 200, &seg) < 0)
                return -1;
            break;
        case SCENE_MESH_CUBE:
            if (!(p[0] > 0.0))
                return fail(c->r, "mesh cube: edge %s must be > 0", w[2]);
            break;
        default: /* plane, wave */
            if (!(p[0] > 0.0))
                return fail(c->r, "mesh %s: size %s must be > 0", w[1], w[2]);
            if (int_range(c, "divisions", n > 1 ? w[3] : "16", p[1], 1, 250, &seg) < 0)
                return -1;
            if (p[3] < 0.0)
                return fail(c->r, "mesh wave: waves %s must be >= 0", w[5]);
            break;
        }
        copy(rd->mesh_param, p, SCENE_MESH_PARAMS);
        rd->obj_path[0] = '\0';
    }
    rd->mesh = mesh_kinds[k].kind;
    snprintf(rd->mesh_where, sizeof rd->mesh_where, "%s:%lu", c->r->name,
             c->r->line);
    return 0;
}

static int st_mesh_colors(ctx *c, char **w, size_t nw)
{
    scene_render *rd = &c->sc->render;
    double v[8];
    int i;

    if (nw == 2 && strcmp(w[1], "none") == 0) {
        rd->colors = SCENE_COLORS_NONE;
        return 0;
    }
    if (nw == 2 && strcmp(w[1], "normal") == 0) {
        rd->colors = SCENE_COLORS_NORMAL;
        return 0;
    }
    if (nw >= 2 && strcmp(w[1], "gradient") == 0) {
        if (nw < 3 || (strcmp(w[2], "x") != 0 && strcmp(w[2], "y") != 0 &&
                       strcmp(w[2], "z") != 0))
            return fail(c->r, "'mesh_colors gradient' needs an axis x|y|z, "
                              "then R G B A R G B A");
        if (nums_exact(c, w, nw, 3, 8, v) < 0)
            return -1;
        rd->colors = SCENE_COLORS_GRADIENT;
        rd->color_axis = w[2][0] - 'x';
        for (i = 0; i < 4; i++) {
            rd->color_a[i] = v[i];
            rd->color_b[i] = v[4 + i];
        }
        return 0;
    }
    return fail(c->r, "mesh_colors '%s' must be none, normal or gradient",
                nw > 1 ? w[1] : "");
}

static int st_model_rotate(ctx *c, char **w, size_t nw)
{
    double v[4], m[16], len, x, y, z;

    if (nums_exact(c, w, nw, 1, 4, v) < 0)
        return -1;
    len = sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
    if (len == 0.0)
        return fail(c->r, "model_rotate: the axis %s %s %s is zero", w[2],
                    w[3], w[4]);
    x = v[1] / len;
    y = v[2] / len;
    z = v[3] / len;
    /* glRotate's matrix */
    mat4d_rotation(m, cos(v[0] * M_PI / 180.0), sin(v[0] * M_PI / 180.0), x, y, z);
    mat4d_mul(c->sc->render.model, m, c->sc->render.model);
    return 0;
}

static int st_model_translate(ctx *c, char **w, size_t nw)
{
    double v[3], m[16];

    if (nums_exact(c, w, nw, 1, 3, v) < 0)
        return -1;
    mat4d_identity(m);
    m[3] = v[0];
    m[7] = v[1];
    m[11] = v[2];
    mat4d_mul(c->sc->render.model, m, c->sc->render.model);
    return 0;
}

static int st_model_scale(ctx *c, char **w, size_t nw)
{
    double v[3], m[16];

    if (nw == 2) {
        if (nums_exact(c, w, nw, 1, 1, v) < 0)
            return -1;
        v[1] = v[2] = v[0];
    } else if (nw == 4) {
        if (nums_exact(c, w, nw, 1, 3, v) < 0)
            return -1;
    } else {
        return fail(c->r, "'model_scale' needs 1 number (S) or 3 (SX SY SZ), "
                          "got %lu",
                    (unsigned long)(nw - 1));
    }
    if (v[0] == 0.0 || v[1] == 0.0 || v[2] == 0.0)
        return fail(c->r, "model_scale: a scale factor of 0 flattens the mesh");
    mat4d_identity(m);
    m[0] = v[0];
    m[5] = v[1];
    m[10] = v[2];
    mat4d_mul(c->sc->render.model, m, c->sc->render.model);
    return 0;
}

static int st_model_reset(ctx *c, char **w, size_t nw)
{
    if (nw != 1)
        return fail(c->r, "'model_reset' takes no argument, got '%s'", w[1]);
    mat4d_identity(c->sc->render.model);
    return 0;
}

static int st_camera(ctx *c, char **w, size_t nw)
{
    static const char *const key[3] = {"eye", "target", "up"};
    double v[9], d[3], cr[3];
    int i, j;

    if (nw != 13 || strcmp(w[1], key[0]) != 0 || strcmp(w[5], key[1]) != 0 ||
        strcmp(w[9], key[2]) != 0)
        return fail(c->r, "'camera' needs: eye X Y Z target X Y Z up X Y Z");
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            char msg[SCENE_ERR_LEN];
            if (scene_parse_number(w[2 + 4 * i + j], &v[3 * i + j], msg,
                                   sizeof msg) < 0)
                return fail(c->r, "camera %s: %s", key[i], msg);
        }
    for (i = 0; i < 3; i++)
        d[i] = v[3 + i] - v[i];
    cr[0] = d[1] * v[8] - d[2] * v[7];
    cr[1] = d[2] * v[6] - d[0] * v[8];
    cr[2] = d[0] * v[7] - d[1] * v[6];
    if (d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0)
        return fail(c->r, "camera: eye and target are the same point");
    if (cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2] <=
        1e-12 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) *
            (v[6] * v[6] + v[7] * v[7] + v[8] * v[8]))
        return fail(c->r, "camera: up %s %s %s is zero or parallel to the "
                          "view direction",
                    w[10], w[11], w[12]);
    copy(c->sc->render.eye, v, 3);
    copy(c->sc->render.target, v + 3, 3);
    copy(c->sc->render.up, v + 6, 3);
    return 0;
}

static int st_perspective(ctx *c, char **w, size_t nw)
{
    double v[3];

    if (nums_exact(c, w, nw, 1, 3, v) < 0)
        return -1;
    if (!(v[0] > 0.0 && v[0] < 180.0))
        return fail(c->r, "perspective: FOVY %s is outside (0, 180) degrees",
                    w[1]);
    if (!(v[1] > 0.0 && v[2] > v[1]))
        return fail(c->r, "perspective: need 0 < NEAR < FAR, got %s %s", w[2],
                    w[3]);
    c->sc->render.fovy = v[0];
    c->sc->render.znear = v[1];
    c->sc->render.zfar = v[2];
    return 0;
}

static int st_image(ctx *c, char **w, size_t nw)
{
    double v[2];
    int wd = 0, ht = 0;

    if (ints_exact(c, w, nw, 1, 2, v) < 0 ||
        int_range(c, "image width", w[1], v[0], 1, 4096, &wd) < 0 ||
        int_range(c, "image height", w[2], v[1], 1, 4096, &ht) < 0)
        return -1;
    c->sc->render.width = wd;
    c->sc->render.height = ht;
    return 0;
}

static int st_background(ctx *c, char **w, size_t nw)
{
    double v[3];
    int i;

    if (nums_exact(c, w, nw, 1, 3, v) < 0)
        return -1;
    for (i = 0; i < 3; i++)
        if (!(v[i] >= 0.0 && v[i] <= 1.0))
            return fail(c->r, "background %s is outside 0..1", w[1 + i]);
    copy(c->sc->render.background, v, 3);
    return 0;
}

static const char *const shading_names[] = {"flat", "gouraud", "pixel"};

static int st_shading(ctx *c, char **w, size_t nw)
{
    if (st_choice(c, w, nw, shading_names, 3, &c->sc->render.shading) < 0)
        return -1;
    if (!c->shading_seen) {
        c->shading_seen = 1;
        c->shading_first = c->sc->render.shading;
        c->shading_first_line = c->r->line;
    } else if (c->sc->render.shading != c->shading_first &&
               c->shading_other_line == 0) {
        c->shading_other = c->sc->render.shading;
        c->shading_other_line = c->r->line;
    }
    return 0;
}

/* `object`: the statements that follow, up to the next `object`, describe
 * a new object (docs/render-scene.md). The current object is kept if it
 * has a statement of its own; the new one starts from the defaults. */
static int st_object(ctx *c, char **w, size_t nw)
{
    scene defaults;

    if (nw != 1)
        return fail(c->r, "'object' takes no argument, got '%s'", w[1]);
    if (!c->own)
        return 0; /* nothing to keep yet: this object goes on */
    if (c->sc->object_count + 1 >= SCENE_MAX_OBJECTS)
        return fail(c->r, "too many objects: at most %d in a scene",
                    SCENE_MAX_OBJECTS);
    scene_object_get(c->sc, &c->sc->object[c->sc->object_count++]);
    scene_defaults(&defaults);
    scene_object_put(c->sc, &defaults.object[0]);
    c->own = 0;
    return 0;
}

static int st_pixel_format(ctx *c, char **w, size_t nw)
{
    /* in SCENE_PIXEL_* order */
    static const char *const names[] = {"rgb888", "rgb565", "rgb565_swap",
                                        "gray4", "mono1"};
    return st_choice(c, w, nw, names, 5, &c->sc->render.pixel_format);
}

static int st_dither(ctx *c, char **w, size_t nw)
{
    return st_flag(c, w, nw, &c->sc->render.dither);
}

static int st_vertices(ctx *c, char **w, size_t nw)
{
    /* in SCENE_VERTICES_* order */
    static const char *const names[] = {"frame", "band"};
    return st_choice(c, w, nw, names, 2, &c->sc->render.vertices);
}

/* `NAME N` with one integer N in lo..hi into *out. */
static int st_int(ctx *c, char **w, size_t nw, int lo, int hi, int *out)
{
    double v;

    if (ints_exact(c, w, nw, 1, 1, &v) < 0)
        return -1;
    return int_range(c, w[0], w[1], v, lo, hi, out);
}

static int st_vertex_cache(ctx *c, char **w, size_t nw)
{
    return st_int(c, w, nw, 0, 65536, &c->sc->render.vertex_cache);
}

static int st_cull(ctx *c, char **w, size_t nw)
{
    return st_flag(c, w, nw, &c->sc->render.cull);
}

static int st_band_height(ctx *c, char **w, size_t nw)
{
    return st_int(c, w, nw, 1, 4096, &c->sc->render.band_height);
}

/* ---- the statement table ------------------------------------------------ */

/* w[0] is the statement word; every handler checks all of its words. */
static const struct {
    const char *word;
    int (*parse)(ctx *c, char **w, size_t nw);
    int per_object; /* belongs to the current object (scene_object) */
} statements[] = {
    {"model", st_model, 0},
    {"material", st_material, 1},
    {"light", st_light, 0},
    {"color_material", st_color_material, 1},
    /* render statements: stored in sc->render, ignored by `eval` */
    {"mesh", st_mesh, 1},
    {"mesh_colors", st_mesh_colors, 1},
    {"model_rotate", st_model_rotate, 1},
    {"model_translate", st_model_translate, 1},
    {"model_scale", st_model_scale, 1},
    {"model_reset", st_model_reset, 1},
    {"camera", st_camera, 0},
    {"perspective", st_perspective, 0},
    {"image", st_image, 0},
    {"background", st_background, 0},
    {"shading", st_shading, 0},
    {"pixel_format", st_pixel_format, 0},
    {"dither", st_dither, 0},
    {"band_height", st_band_height, 0},
    {"cull", st_cull, 0},
    {"vertices", st_vertices, 0},
    {"vertex_cache", st_vertex_cache, 0},
    {"object", st_object, 0},
};

/* The end of the file: the last object kept, the top-level object fields
 * set to the first object's, and the shading modes checked. */
static int finish_objects(ctx *c)
{
    scene *sc = c->sc;

    if (c->own || sc->object_count == 0)
        scene_object_get(sc, &sc->object[sc->object_count++]);
    scene_object_put(sc, &sc->object[0]);
    if (sc->object_count > 1 && c->shading_other_line != 0) {
        c->r->line = c->shading_other_line;
        return fail(c->r, "shading %s differs from 'shading %s' at line %lu: "
                          "the objects of a frame share one shading mode "
                          "(the renderer's fxl_raster_config.shading)",
                    shading_names[c->shading_other],
                    shading_names[c->shading_first], c->shading_first_line);
    }
    return 0;
}

int scene_read(FILE *f, const char *name, scene *sc, char *err,
               size_t errlen)
{
    reader r;
    ctx c;
    int got, rc = 0;

    memset(&r, 0, sizeof r);
    r.f = f;
    r.name = name;
    r.err = err;
    r.errlen = errlen;
    memset(&c, 0, sizeof c);
    c.r = &r;
    c.sc = sc;
    scene_defaults(sc);
    sc->object_count = 0; /* objects are kept as they end */
    while ((got = next_line(&r)) > 0) {
        size_t i;
        int found = 0;
        for (i = 0; i < NELEM(statements); i++) {
            if (strcmp(r.word[0], statements[i].word) == 0) {
                found = 1;
                if (statements[i].parse(&c, r.word, r.nword) < 0)
                    rc = -1;
                else if (statements[i].per_object)
                    c.own = 1;
                break;
            }
        }
        if (!found)
            rc = fail(&r, "unknown statement '%s'", r.word[0]);
        if (rc < 0)
            break;
    }
    if (got < 0)
        rc = -1;
    if (rc == 0)
        rc = finish_objects(&c);
    reader_free(&r);
    return rc;
}

int scene_load(const char *path, scene *sc, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    int rc;

    if (f == NULL) {
        put(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    rc = scene_read(f, path, sc, err, errlen);
    fclose(f);
    return rc;
}

/* ---- samples ------------------------------------------------------------ */

int samples_load(const char *path, const scene *sc, scene_sample **out,
                 size_t *count, char *err, size_t errlen)
{
    int use_stdin = path == NULL || strcmp(path, "-") == 0;
    int with_color = sc != NULL && sc->color_material != SCENE_CM_NONE;
    scene_sample *s = NULL;
    size_t n = 0, cap = 0;
    reader r;
    int got, rc = 0;

    *out = NULL;
    *count = 0;
    memset(&r, 0, sizeof r);
    r.name = use_stdin ? "<stdin>" : path;
    r.err = err;
    r.errlen = errlen;
    r.f = use_stdin ? stdin : fopen(path, "r");
    if (r.f == NULL) {
        put(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    while ((got = next_line(&r)) > 0) {
        double v[10];
        size_t i;

        if (r.nword != 6 && !(with_color && r.nword == 10)) {
            if (with_color)
                rc = fail(&r,
                          "a sample needs 6 numbers (X Y Z NX NY NZ) or 10 "
                          "(X Y Z NX NY NZ R G B A), got %lu",
                          (unsigned long)r.nword);
            else
                rc = fail(&r,
                          "a sample needs 6 numbers (X Y Z NX NY NZ), got %lu"
                          "%s",
                          (unsigned long)r.nword,
                          r.nword == 10 ? " (a vertex colour needs "
                                          "color_material in the scene)"
                                        : "");
            break;
        }
        for (i = 0; i < r.nword; i++) {
            char msg[SCENE_ERR_LEN];
            if (scene_parse_number(r.word[i], &v[i], msg, sizeof msg) < 0) {
                rc = fail(&r, "%s", msg);
                break;
            }
        }
        if (rc < 0)
            break;
        if (n == cap) {
            size_t ncap = cap ? 2 * cap : 64;
            scene_sample *ns = realloc(s, ncap * sizeof *ns);
            if (ns == NULL) {
                rc = fail(&r, "out of memory");
                break;
            }
            s = ns;
            cap = ncap;
        }
        copy(s[n].pos, v, 3);
        copy(s[n].normal, v + 3, 3);
        if (r.nword == 10)
            copy(s[n].color, v + 6, 4);
        else
            s[n].color[0] = s[n].color[1] = s[n].color[2] =
                s[n].color[3] = 1.0;
        n++;
    }
    if (got < 0)
        rc = -1;
    if (!use_stdin)
        fclose(r.f);
    reader_free(&r);
    if (rc < 0) {
        free(s);
        return -1;
    }
    *out = s;
    *count = n;
    return 0;
}
