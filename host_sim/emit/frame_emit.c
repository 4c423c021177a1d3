/*
 * frame_emit.c - a renderer frame's set-up as C initialisers (frame_emit.h).
 * Positional initialisers in fxl_raster_config's member order, so the file
 * builds as C99 and C++ alike; the enums are cast from their values.
 */
#include "emit/frame_emit.h"

void frame_emit_mat(FILE *o, const fxl_mat4 *m)
{
    int r, c;

    fprintf(o, "{{");
    for (r = 0; r < 4; r++) {
        fprintf(o, "%s{", r ? ", " : "");
        for (c = 0; c < 4; c++)
            fprintf(o, "%s%ld", c ? ", " : "", (long)m->m[r][c]);
        fprintf(o, "}");
    }
    fprintf(o, "}}");
}

void frame_emit_config(FILE *o, const char *name, const fxl_raster_config *cfg)
{
    fprintf(o, "extern const fxl_raster_config %s;\n", name);
    fprintf(o, "const fxl_raster_config %s = {\n", name);
    fprintf(o, "    %d, %d, %d, (fxl_pixel_format)%d, (fxl_shading)%d, %d, %d,\n",
            cfg->width, cfg->height, cfg->band_height, (int)cfg->format,
            (int)cfg->shading, cfg->dither, cfg->cull);
    fprintf(o, "    {%ld, %ld, %ld, %ld},\n    ", (long)cfg->background.r,
            (long)cfg->background.g, (long)cfg->background.b,
            (long)cfg->background.a);
    frame_emit_mat(o, &cfg->projection);
    fprintf(o, ",\n    (fxl_vertex_mode)%d\n};\n", (int)cfg->vertices);
}
