/*
 * output.h - the one place host_sim writes an output file (`render -o`,
 * `mesh -o`, `compile -o`), so that every command treats a path the same:
 *
 *   - "-" is standard output.
 *   - A regular file, or a name that does not exist yet, is written to a
 *     temporary file beside it (NAME.tmpXXXXXX) that is renamed over NAME
 *     only when everything was written, flushed and synced: the file is
 *     then complete, or absent / as it was before (a disk that fills, a
 *     file size limit, a failed frame). A file being replaced keeps its
 *     permission bits; a new one gets 0666 less the umask, as fopen would.
 *   - A symbolic link is followed to its target, and the target is replaced
 *     that way, so the link stays a link.
 *   - Anything else that can be opened for writing (a character device such
 *     as /dev/null, a FIFO, a terminal) and any path naming an open file
 *     descriptor (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/...) is written
 *     through in place: replacing it by a plain file would be wrong (as
 *     root, `-o /dev/null` would replace /dev/null) and a pipe cannot be
 *     renamed. Such a stream cannot be taken back: a failure part way
 *     leaves what was written (the message and exit status say so).
 *   - A directory is refused ("'out/' is a directory").
 *
 * Every failure prints one message on stderr, "WHO: ..." naming the path as
 * given, and returns -1.
 */
#ifndef HOST_OUTPUT_H
#define HOST_OUTPUT_H

#include <stdio.h>

#define OUT_PATH_LEN 4096

typedef struct {
    FILE *f;                     /* write the contents here */
    const char *who;             /* message prefix, e.g. "host_sim render" */
    const char *path;            /* as given, for messages */
    char dest[OUT_PATH_LEN];     /* the regular file replaced (links followed) */
    char tmp[OUT_PATH_LEN + 16]; /* its temporary file; "" for a stream */
    int stream;                  /* 1: written through in place */
} out_file;

/* 1 when path is written through in place ("-", a device, a FIFO, an open
 * file descriptor's name), 0 when it is a regular file or does not exist
 * (it will be written atomically). Callers that write several files from
 * one path (render --frames) use it to choose one stream or numbered files. */
int out_is_stream(const char *path);

/* Opens path for writing (see above). Returns 0 with o->f ready, or -1
 * with a message ("WHO: 'PATH' is a directory", "WHO: cannot create
 * 'PATH': reason"). who and path must stay valid until commit/abort. */
int out_open(out_file *o, const char *who, const char *path);

/* Finishes the output: flush, check every earlier write, close, and for a
 * regular file sync and rename over the destination. Returns 0, or -1 with
 * "WHO: cannot write 'PATH': reason" (the temporary file is removed and
 * the destination is as it was). o->f is closed either way. */
int out_commit(out_file *o);

/* Gives the output up: closes it and removes the temporary file (the
 * destination is as it was; a stream keeps what was written). No message. */
void out_abort(out_file *o);

#endif
