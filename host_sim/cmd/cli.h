/*
 * cli.h - what the host_sim commands check the same way: an integer option
 * value, and a scene's lights against the library's FXL_MAX_LIGHTS.
 */
#ifndef HOST_SIM_CLI_H
#define HOST_SIM_CLI_H

#include "scene/scene.h"

/* v as a decimal integer in lo..hi into *out. Returns 0, or -1 with
 * "WHO: OPT needs an integer LO..HI, got 'V'" on stderr (v may be NULL:
 * printed as ''). Out of range is refused, never clamped or wrapped. */
int cli_int(const char *who, const char *opt, const char *v, long lo, long hi,
            long *out);

/* 0 when every light the scene at path enables is one the library was
 * built with (FXL_MAX_LIGHTS), else -1 with "PATH: light N is used, but
 * the library was built with FXL_MAX_LIGHTS=M" on stderr. */
int cli_lights_fit(const char *path, const scene *sc);

#endif
