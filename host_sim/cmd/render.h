/*
 * render.h - `host_sim render SCENE [-o OUT.ppm] [--frames N] ...` and
 * `host_sim mesh SCENE [-o OUT.c|-] [--name NAME]` (docs/render-scene.md);
 * the output files: output.h.
 */
#ifndef HOST_RENDER_H
#define HOST_RENDER_H

/* Exit status: 0; 2 for a usage, scene or OBJ error or a panel that cannot
 * be opened (message on stderr, no output file); 1 for a failure writing
 * the output or an unexpected library error. */
int render_main(const char *prog, int argc, char **argv);

/* The scene's mesh as C data for a firmware build. Same statuses. */
int mesh_main(const char *prog, int argc, char **argv);

#endif
