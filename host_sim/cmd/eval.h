/*
 * eval.h - `host_sim eval SCENE [SAMPLES]`: light a list of samples and
 * print one colour a line (docs/scene-format.md, "eval").
 */
#ifndef HOST_EVAL_H
#define HOST_EVAL_H

/* prog is the program name for messages; argv[0..argc-1] are the words
 * after the mode ("eval"). Returns the exit status: 0, 2 for a usage,
 * scene or samples error (message on stderr, nothing on stdout), 1 for a
 * failure writing the output or an unexpected library error. */
int eval_main(const char *prog, int argc, char **argv);

#endif
