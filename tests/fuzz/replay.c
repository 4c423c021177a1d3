/*
 * replay.c - runs a libFuzzer target's LLVMFuzzerTestOneInput() on files,
 * without libFuzzer: the regression test of the fuzz findings (make test).
 *
 *     test_fuzz_TARGET [FILE|DIR]...
 *
 * Without arguments it replays the directories compiled in as REPLAY_DIRS
 * (colon-separated: tests/fuzz/regressions/TARGET and
 * tests/fuzz/corpus/TARGET). Every regular file of a directory is one input
 * (README* files are skipped). A failing input aborts (the harness's
 * checks) or is reported by the sanitizers in a sanitized build. Exit
 * status 0 when every input passed, 2 when a file cannot be read or a
 * directory is missing or empty.
 */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
void fuzz_target_summary(FILE *o);

#ifndef REPLAY_DIRS
#define REPLAY_DIRS ""
#endif

static int run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t len = 0, cap = 0, got;

    if (f == NULL) {
        perror(path);
        return -1;
    }
    for (;;) {
        if (len == cap) {
            uint8_t *nb = realloc(buf, cap ? 2 * cap : 4096);
            if (nb == NULL) {
                fclose(f);
                free(buf);
                return -1;
            }
            buf = nb;
            cap = cap ? 2 * cap : 4096;
        }
        got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0)
            break;
    }
    fclose(f);
    /* a copy of exactly `len` bytes, so ASan sees reads past the end */
    {
        uint8_t *exact = malloc(len ? len : 1);
        if (exact == NULL) {
            free(buf);
            return -1;
        }
        memcpy(exact, buf, len);
        free(buf);
        LLVMFuzzerTestOneInput(exact, len);
        free(exact);
    }
    return 0;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Returns the number of inputs run, -1 on an error. */
static long run_path(const char *path)
{
    struct stat sb;
    DIR *d;
    struct dirent *e;
    char **names = NULL;
    size_t n = 0, cap = 0, i;
    long count = 0;

    if (stat(path, &sb) != 0) {
        perror(path);
        return -1;
    }
    if (!S_ISDIR(sb.st_mode))
        return run_file(path) == 0 ? 1 : -1;
    d = opendir(path);
    if (d == NULL) {
        perror(path);
        return -1;
    }
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.' || strncmp(e->d_name, "README", 6) == 0)
            continue;
        if (n == cap) {
            char **nn = realloc(names, (cap ? 2 * cap : 64) * sizeof *nn);
            if (nn == NULL)
                return -1;
            names = nn;
            cap = cap ? 2 * cap : 64;
        }
        names[n] = malloc(strlen(path) + strlen(e->d_name) + 2);
        if (names[n] == NULL)
            return -1;
        sprintf(names[n], "%s/%s", path, e->d_name);
        n++;
    }
    closedir(d);
    if (n > 0)
        qsort(names, n, sizeof *names, cmp_str);
    for (i = 0; i < n; i++) {
        if (stat(names[i], &sb) == 0 && S_ISREG(sb.st_mode)) {
            if (run_file(names[i]) != 0)
                count = -1;
            else if (count >= 0)
                count++;
        }
        free(names[i]);
    }
    free(names);
    return count;
}

int main(int argc, char **argv)
{
    long total = 0, k;
    int i, bad = 0;

    if (argc > 1) {
        for (i = 1; i < argc; i++) {
            k = run_path(argv[i]);
            if (k < 0)
                bad = 1;
            else
                total += k;
        }
    } else {
        char dirs[] = REPLAY_DIRS;
        char *p = dirs, *c;
        if (!*p) {
            fprintf(stderr, "replay: no inputs given\n");
            return 2;
        }
        for (;;) {
            c = strchr(p, ':');
            if (c)
                *c = '\0';
            k = run_path(p);
            if (k < 0) {
                bad = 1;
            } else {
                printf("replayed %ld inputs from %s\n", k, p);
                total += k;
            }
            if (!c)
                break;
            p = c + 1;
        }
    }
    fuzz_target_summary(stdout);
    printf("replayed %ld inputs: %s\n", total, bad ? "ERROR" : "all passed");
    if (total == 0) {
        fprintf(stderr, "replay: no inputs found\n");
        return 2;
    }
    return bad ? 2 : 0;
}
