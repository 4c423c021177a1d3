/*
 * output.c - host_sim's output files: atomic replacement of regular files,
 * write-through for everything else (output.h).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/output.h"

/* Names of an open file descriptor rather than of a file: what they point
 * to is the descriptor's file, and renaming a new file over it would not
 * change what the descriptor writes to (or would fail beside a pipe). */
static int names_descriptor(const char *p)
{
    return strcmp(p, "/dev/stdout") == 0 || strcmp(p, "/dev/stderr") == 0 ||
           strncmp(p, "/dev/fd/", 8) == 0 || strncmp(p, "/proc/", 6) == 0;
}

/* Follows the symbolic links from path to the name they end at (which may
 * not exist yet: a dangling link creates its target). Returns 0 with that
 * name in dest, 1 when the chain reaches a descriptor name (a stream), -1
 * with errno set. */
static int follow_links(const char *path, char *dest, size_t len)
{
    char link[OUT_PATH_LEN], next[OUT_PATH_LEN];
    int hops;

    if (strlen(path) >= len) {
        errno = ENAMETOOLONG;
        return -1;
    }
    strcpy(dest, path);
    for (hops = 0;; hops++) {
        struct stat st;
        const char *slash;
        ssize_t n;
        int k;

        if (names_descriptor(dest))
            return 1;
        if (lstat(dest, &st) != 0) {
            if (errno == ENOENT)
                return 0; /* a new file (or a missing directory: mkstemp says) */
            return -1;
        }
        if (!S_ISLNK(st.st_mode))
            return 0;
        if (hops == 40) {
            errno = ELOOP;
            return -1;
        }
        n = readlink(dest, link, sizeof link - 1);
        if (n < 0)
            return -1;
        link[n] = '\0';
        /* a relative link is relative to the directory holding the link */
        slash = strrchr(dest, '/');
        if (link[0] == '/' || slash == NULL)
            k = snprintf(next, sizeof next, "%s", link);
        else
            k = snprintf(next, sizeof next, "%.*s%s", (int)(slash - dest + 1),
                         dest, link);
        if (k < 0 || (size_t)k >= len) {
            errno = ENAMETOOLONG;
            return -1;
        }
        memcpy(dest, next, (size_t)k + 1);
    }
}

int out_is_stream(const char *path)
{
    char dest[OUT_PATH_LEN];
    struct stat st;
    int r;

    if (strcmp(path, "-") == 0)
        return 1;
    r = follow_links(path, dest, sizeof dest);
    if (r != 0)
        return r > 0;
    return stat(dest, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

static int cannot_create(out_file *o, int err)
{
    fprintf(stderr, "%s: cannot create '%s': %s\n", o->who, o->path,
            strerror(err));
    return -1;
}

int out_open(out_file *o, const char *who, const char *path)
{
    struct stat st;
    mode_t mode;
    int r, fd;

    memset(o, 0, sizeof *o);
    o->who = who;
    o->path = path;
    if (strcmp(path, "-") == 0) {
        o->f = stdout;
        o->stream = 1;
        errno = 0;
        return 0;
    }
    r = follow_links(path, o->dest, sizeof o->dest);
    if (r < 0)
        return cannot_create(o, errno);
    /* a new file: 0666 less the umask, as fopen would (mkstemp makes 0600) */
    mode = umask(0);
    umask(mode);
    mode = 0666 & ~mode;
    if (r == 0) {
        if (stat(o->dest, &st) == 0) {
            if (S_ISDIR(st.st_mode)) {
                fprintf(stderr, "%s: '%s' is a directory\n", who, path);
                return -1;
            }
            if (S_ISREG(st.st_mode))
                mode = st.st_mode & 07777; /* the file it replaces keeps its mode */
            else
                r = 1;
        } else if (errno != ENOENT) {
            return cannot_create(o, errno);
        }
    }
    if (r == 1) {
        o->stream = 1;
        o->f = fopen(path, "wb");
        if (o->f == NULL)
            return cannot_create(o, errno);
        errno = 0;
        return 0;
    }
    if ((size_t)snprintf(o->tmp, sizeof o->tmp, "%s.tmpXXXXXX", o->dest) >= sizeof o->tmp) {
        o->tmp[0] = '\0';
        return cannot_create(o, ENAMETOOLONG);
    }
    fd = mkstemp(o->tmp);
    if (fd < 0) {
        o->tmp[0] = '\0';
        return cannot_create(o, errno);
    }
    if (fchmod(fd, mode) != 0 || (o->f = fdopen(fd, "wb")) == NULL) {
        int err = errno;
        close(fd);
        unlink(o->tmp);
        o->tmp[0] = '\0';
        return cannot_create(o, err);
    }
    /* errno now only changes when a write fails: out_commit reports it */
    errno = 0;
    return 0;
}

int out_commit(out_file *o)
{
    int err = 0;

    if (o->f == NULL)
        return -1;
    /* a write that failed earlier leaves the error flag and errno */
    if (fflush(o->f) != 0 || ferror(o->f))
        err = errno ? errno : EIO;
    if (!err && !o->stream && fsync(fileno(o->f)) != 0)
        err = errno;
    if (o->f != stdout && fclose(o->f) != 0 && !err)
        err = errno ? errno : EIO;
    o->f = NULL;
    if (!o->stream) {
        if (!err && rename(o->tmp, o->dest) != 0)
            err = errno;
        if (err)
            unlink(o->tmp);
        o->tmp[0] = '\0';
    }
    if (err) {
        fprintf(stderr, "%s: cannot write '%s': %s\n", o->who, o->path,
                strerror(err));
        return -1;
    }
    return 0;
}

void out_abort(out_file *o)
{
    if (o->f != NULL && o->f != stdout)
        fclose(o->f);
    o->f = NULL;
    if (o->tmp[0] != '\0')
        unlink(o->tmp);
    o->tmp[0] = '\0';
}
