/**
 * @file fxl_raster.h
 * @brief A band renderer for lit triangle meshes, integer only.
 *
 * The frame is produced band by band (1..height lines) into a colour band
 * and a depth band the caller owns, and each finished band goes to a
 * fxl_flush_fn (fxl_display.h). Nothing is allocated; there is no global
 * state. Per frame:
 *
 *   1. vertex pass, once per object: every vertex is transformed
 *      (modelview, projection), classified against the clip planes and
 *      projected; once the triangles are sorted (step 2), the vertices of
 *      those a band can draw are lit with Gouraud shading
 *      (fxl_shade_batch) and their colours kept. Results go to the
 *      object's `work` array.
 *      (FXL_VERTICES_BAND: no vertex pass and no work array; steps 2 and 3
 *      transform, and light, each triangle's vertices where they need them.)
 *   2. with bin memory (fxl_raster_set_bins()): the triangles sorted by
 *      the bands they touch, once;
 *   3. per band: clear colour and depth, then for each triangle that
 *      touches the band: clip (near, far and a guard band, in clip space),
 *      cull, set up its edges, and fill one span per line with a depth test
 *      and the shading mode's colour.
 *
 * Conventions (OpenGL's): vectors are columns, out = M * v, matrices are
 * m[row][col] (the transpose of glLoadMatrix's array). Eye space looks down
 * -z; clip space keeps -w <= z <= w; a triangle is front-facing when its
 * vertices are counter-clockwise on screen (glFrontFace(GL_CCW)). Depth test
 * GL_LESS, depth range [0, 1] mapped to 0..65535.
 *
 * Rasterisation: vertices snap to 1/16 pixel; pixel centres are sampled and
 * the top-left fill rule applies, so triangles that share an edge neither
 * overlap nor leave a gap. Interpolation is perspective-correct at the
 * start of each span and every FXL_RASTER_SEG pixels, and linear between
 * (one pair of divides per segment, none per pixel); a Gouraud triangle
 * whose perspective is provably negligible (FXL_RASTER_AFFINE, fxl_config.h:
 * within half an 8-bit step by default) takes a screen-space colour plane
 * instead (no divide a span).
 *
 * RAM (all caller-provided), for a frame W x H with bands of B lines:
 *   sizeof(fxl_raster)                         state (168 bytes on Cortex-M)
 *   FXL_RASTER_BAND_BYTES(W, B, format)        colour band: W * B * 3 RGB888,
 *                                              W * B * 2 RGB565(_SWAP),
 *                                              (W + 1) / 2 * B GRAY4,
 *                                              W * ((B + 7) / 8) MONO1;
 *                                              twice in two-buffer mode
 *   W * B * 2                                  depth band  (FXL_RASTER_DEPTH_BYTES)
 *   vertex_count * sizeof(fxl_raster_vertex)   per object (28 bytes a vertex),
 *                                              none with FXL_VERTICES_BAND
 *                                              (more time: docs/bench.md)
 *   FXL_RASTER_BIN_BYTES(pairs, bands)         bins, optional (fxl_raster_set_bins);
 *                                              a byte a triangle more sorts faster
 *   FXL_RASTER_VCACHE_BYTES(entries)           FXL_VERTICES_BAND's vertex cache,
 *                                              optional (fxl_raster_set_vertex_cache)
 *   and 4,344 bytes of stack below fxl_raster_draw on Cortex-M0+ -Os
 *   (clip polygons, a shading batch, per-pixel lighting; `make stack`), plus
 *   the flush callback's. 240 x 240 RGB565 with B = 16: 7680 + 7680 bytes
 *   of band.
 */
#ifndef FXL_RASTER_H
#define FXL_RASTER_H

#include <stddef.h>
#include <stdint.h>
#include "fxl_display.h"
#include "fxl_fixed.h"
#include "fxl_light.h"
#include "fxl_mat.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Largest frame side, in pixels (keeps every edge product within 64 bits
 * with the guard band, see fxl_raster_clip.c). */
#define FXL_RASTER_MAX_DIM 4096

/* 4x4 matrices (fxl_mat4, product, builders): fxl_mat.h */

/* ---- meshes ---------------------------------------------------------------- */

/** An indexed triangle mesh in object space (may live in flash: `host_sim
 * mesh` writes one as C data). */
typedef struct {
    const fxl_vec3 *positions; /**< object space, Q16.16 */
    const fxl_vec3 *normals;   /**< object space, any length (about 1 is best:
                                  normals of length < 2^-8 lose precision) */
    const fxl_color *colors;   /**< per-vertex colour for colour material, or
                                  NULL (1, 1, 1, 1) */
    const uint16_t *indices;   /**< 3 per triangle, counter-clockwise = front */
    uint32_t vertex_count;     /**< 1..65536 */
    uint32_t triangle_count;   /**< number of triangles (3 indices each) */
} fxl_mesh;

/** Per-vertex results of the vertex pass (the caller's RAM, 28 bytes a
 * vertex; read nothing from it). A triangle that crosses a clip plane
 * transforms its vertices again from the mesh (the same bits). */
typedef struct {
    /** Screen position, 1/16 pixel (when out == 0). */
    /**@{*/
    int32_t sx, sy;     /* screen position, 1/16 pixel (when out == 0) */
    /**@}*/
    fxl_fixed w;        /**< clip-space w, Q16.16 (when out == 0) */
    uint16_t sz;        /**< depth 0..65535 (when out == 0) */
    uint8_t out;        /**< clip planes the vertex is outside of (bits) */
    uint8_t pad;        /**< 1 once lit (or marked to be lit) */
    /** Gouraud: lit front / back colour, 0..65535; with separate specular
     * the primary / secondary colour; flat and per-pixel shading: the
     * eye-space normal, split in 16-bit halves. (An object whose program
     * is two-sided with separate specular, drawn with cull 0, needs four
     * colours a vertex: it is drawn as FXL_VERTICES_BAND draws, its work
     * array unused.) */
    uint16_t col[2][3];
} fxl_raster_vertex;

/** One mesh placed in the scene. Zero-initialise it (`= {0}` or memset)
 * before setting the fields: a member added later then keeps its default. */
typedef struct {
    const fxl_mesh *mesh;      /**< the mesh (not copied) */
    fxl_mat4 modelview;        /**< object -> eye space */
    /** mesh->vertex_count entries (FXL_VERTICES_FRAME); unused, may be
     * NULL, with FXL_VERTICES_BAND */
    fxl_raster_vertex *work;
    /** The program that lights this object (its vertex pass, flat and
     * per-pixel shading), so objects of different materials share one
     * fxl_raster_draw() call; NULL: the program passed to fxl_raster_draw().
     * The frame's shading mode (fxl_raster_config.shading) is the same for
     * every object. */
    const fxl_program *program;
} fxl_raster_object;

/* ---- the renderer ------------------------------------------------------ */

/** Where the lighting equation is evaluated. */
typedef enum {
    FXL_SHADE_FLAT = 0,    /**< lit once per triangle: at its centroid, with
                              its geometric normal (turned to agree with
                              its vertex normals); GL lights the provoking
                              vertex instead */
    FXL_SHADE_GOURAUD = 1, /**< lit per vertex (once per frame), colours
                              interpolated */
    FXL_SHADE_PIXEL = 2    /**< eye position, normal and vertex colour
                              interpolated, lit (fxl_shade_batch, a few
                              pixels a call) at each visible pixel */
} fxl_shading;

/** Where the vertex pass keeps its results: RAM against time. */
typedef enum {
    /** Once per frame, into each object's `work` array
     * (vertex_count * sizeof(fxl_raster_vertex) bytes): every vertex
     * transformed and lit once. */
    FXL_VERTICES_FRAME = 0,
    /** No work array (`work` may be NULL): a triangle's three vertices are
     * transformed again wherever it is looked at (sorting into bins, and
     * each band it touches) and lit again in each band it is drawn in.
     * No vertex RAM; the same pixels, bit for bit; more time (a vertex
     * shared by six triangles is lit up to six times a band it is in). */
    FXL_VERTICES_BAND = 1
} fxl_vertex_mode;

/** A frame's configuration, checked and kept by fxl_raster_init(). */
typedef struct {
    /** Frame width and height in pixels, 1..FXL_RASTER_MAX_DIM. */
    /**@{*/
    int width, height;        /* 1..FXL_RASTER_MAX_DIM */
    /**@}*/
    int band_height;          /**< lines per band, 1..height */
    fxl_pixel_format format;  /**< a ::fxl_pixel_format (MONO1: band_height
                                 a multiple of 8, or the frame's height) */
    fxl_shading shading;      /**< FXL_SHADE_FLAT, FXL_SHADE_GOURAUD or FXL_SHADE_PIXEL */
    int dither;               /**< 1: 4x4 ordered (Bayer) dither for RGB565,
                                 RGB565_SWAP, GRAY4 and MONO1, in screen
                                 coordinates (bands do not change the
                                 pattern); ignored for RGB888 */
    int cull;                 /**< 1: back faces are dropped; 0: they are
                                 drawn with the back colour (fxl_shade's
                                 `back`: the back material lit with -n when
                                 the program is two-sided, else the front
                                 colour) */
    fxl_color background;     /**< Q16.16, each channel clamped to [0, 1] */
    fxl_mat4 projection;      /**< eye -> clip space */
    /** FXL_VERTICES_FRAME (0, the default of a zeroed configuration) or
     * FXL_VERTICES_BAND: see ::fxl_vertex_mode */
    fxl_vertex_mode vertices;
} fxl_raster_config;

/* the renderer's layout (for sizeof only): fxl_raster */
#include "fxl_raster_private.h"

/** Bytes one pixel of each byte-sized ::fxl_pixel_format takes in the
 * colour band (GRAY4 and MONO1 pack several pixels into a byte: see
 * FXL_PIXEL_BITS and FXL_RASTER_BAND_BYTES). */
/**@{*/
#define FXL_PIXEL_RGB888_BYTES 3u /* R, G, B */
#define FXL_PIXEL_RGB565_BYTES 2u /* one uint16_t (RGB565_SWAP: two bytes) */
/**@}*/

/** Bits a pixel of pixel format `format` (a ::fxl_pixel_format) holds: 24,
 * 16, 16, 4 or 1; 0 for a value that is no format. An integer constant
 * expression for a constant `format`.
 * @param format a ::fxl_pixel_format
 * @return 24 RGB888, 16 RGB565 and RGB565_SWAP, 4 GRAY4, 1 MONO1, else 0 */
#define FXL_PIXEL_BITS(format)                                             \
    ((format) == FXL_PIXEL_RGB888        ? 24u                             \
     : (format) == FXL_PIXEL_RGB565      ? 16u                             \
     : (format) == FXL_PIXEL_RGB565_SWAP ? 16u                             \
     : (format) == FXL_PIXEL_GRAY4       ? 4u                              \
     : (format) == FXL_PIXEL_MONO1       ? 1u                              \
                                         : 0u)

/** Whole bytes a pixel of pixel format `format` takes in the colour band:
 * 3 for RGB888, 2 for RGB565 and RGB565_SWAP; 0 for the sub-byte formats
 * (GRAY4, MONO1), whose bands FXL_RASTER_BAND_BYTES sizes, and for a value
 * that is no format. An integer constant expression for a constant
 * `format`.
 * @param format a ::fxl_pixel_format
 * @return 3, 2 or 0 */
#define FXL_PIXEL_BYTES(format)                                            \
    ((format) == FXL_PIXEL_RGB888          ? FXL_PIXEL_RGB888_BYTES        \
     : ((format) == FXL_PIXEL_RGB565 ||                                    \
        (format) == FXL_PIXEL_RGB565_SWAP) ? FXL_PIXEL_RGB565_BYTES        \
                                           : 0u)

/** Bytes of the colour band buffer for a frame `width` wide, bands of
 * `band_height` lines and pixel format `format`, exact for every format:
 * width * band_height * FXL_PIXEL_BYTES for RGB888 and the RGB565s;
 * GRAY4 (width + 1) / 2 bytes a line; MONO1 (band_height + 7) / 8 pages
 * of width bytes; 0 for a value that is no format. Also the bytes a flush
 * of a band that many lines high receives. An integer constant expression
 * for constant arguments.
 * @param width       frame width in pixels
 * @param band_height lines per band
 * @param format      a ::fxl_pixel_format
 * @return the size as a size_t */
#define FXL_RASTER_BAND_BYTES(width, band_height, format)                  \
    ((format) == FXL_PIXEL_GRAY4                                           \
         ? ((size_t)(width) + 1u) / 2u * (size_t)(band_height)             \
     : (format) == FXL_PIXEL_MONO1                                         \
         ? (size_t)(width) * (((size_t)(band_height) + 7u) / 8u)           \
         : (size_t)(width) * (size_t)(band_height) * FXL_PIXEL_BYTES(format))
/** Bytes of the depth band buffer (16 bits a pixel).
 * @param width       frame width in pixels
 * @param band_height lines per band
 * @return the size as a size_t */
#define FXL_RASTER_DEPTH_BYTES(width, band_height)                         \
    ((size_t)(width) * (size_t)(band_height) * 2u)

/** Checks the configuration and keeps it with the two band buffers: pixels
 * (FXL_RASTER_BAND_BYTES, aligned for uint16_t) and depth
 * (FXL_RASTER_DEPTH_BYTES). Errors: FXL_ERR_NULL, FXL_ERR_RANGE (size, band
 * height; for FXL_PIXEL_MONO1 also a band height that is neither a multiple
 * of 8 nor the frame's height, since every band must start a page),
 * FXL_ERR_ENUM (format, shading, vertices).
 * @param r      the renderer to set up
 * @param cfg    the configuration (copied)
 * @param pixels the colour band buffer (kept, owned by the caller)
 * @param depth  the depth band buffer (kept, owned by the caller)
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_RANGE, #FXL_ERR_ENUM */
fxl_status fxl_raster_init(fxl_raster *r, const fxl_raster_config *cfg,
                           void *pixels, uint16_t *depth);

/** Lines per band give this many bands for a frame `height` lines high.
 * @param height      frame height in lines
 * @param band_height lines per band
 * @return the number of bands, ceil(height / band_height) */
#define FXL_RASTER_BANDS(height, band_height)                              \
    (((size_t)(height) + (size_t)(band_height) - 1u) / (size_t)(band_height))

/** Bytes of bin memory (fxl_raster_set_bins()) for `pairs` (triangle,
 * band) pairs in `bands` bands: a 16-bit start a band (and one more) and a
 * 16-bit triangle number a pair. A triangle inside the frame's clip planes
 * counts once for each band its rows touch (a triangle no taller than a
 * band: at most 2); one crossing a clip plane (near, far, guard band)
 * counts for every band; culled ones and ones outside a plane count
 * nothing. `pairs` = triangles * bands always suffices. The bins are used
 * when the frame's pairs fit, at most 65,535 of them, and the frame has at
 * most 65,535 triangles; otherwise the frame is drawn without them (the
 * same pixels, more time). In a frame of at most 127 bands, room for a
 * byte a triangle more, FXL_RASTER_BIN_BYTES(pairs + (triangles + 1) / 2,
 * bands) (what fxl_raster_bins_needed() reports), lets the sort keep each
 * triangle's bands from its first pass for its second instead of finding
 * them again (Cortex-M0+ bench frame: 1.8% fewer cycles); the same bins
 * either way. The memory past the pairs (unread once the bins are sorted)
 * is also the carry of a Gouraud frame: FXL_RASTER_BIN_BYTES(pairs, bands)
 * + FXL_RASTER_CARRY_BYTES(slots) holds `slots` slots (see
 * fxl_raster_set_bins()).
 * @param pairs (triangle, band) pairs the bins must hold
 * @param bands bands of the frame (FXL_RASTER_BANDS())
 * @return the size as a size_t */
#define FXL_RASTER_BIN_BYTES(pairs, bands)                                 \
    (2u * ((size_t)(bands) + 1u) + 2u * (size_t)(pairs))

/** Bytes of `slots` carry slots, past the pairs in the bin memory (see
 * fxl_raster_set_bins()): 34 a slot (a 16-bit triangle number and eight
 * 32-bit steps of a triangle's colour and depth plane, in 16-bit halves).
 * An integer constant expression for a constant `slots`.
 * @param slots carry slots
 * @return the size as a size_t */
#define FXL_RASTER_CARRY_BYTES(slots) (34u * (size_t)(slots))

/** Gives the renderer bin memory (the caller's, kept until the next call;
 * its contents are scratch, rewritten by every fxl_raster_draw()). With
 * bins each frame sorts its triangles by band once, after the vertex pass,
 * and each band visits only its own triangles; without them (bins NULL or
 * bytes 0: the state after fxl_raster_init()), or when they are too small
 * for a frame, every band walks every triangle. The pixels are the same
 * either way: a band draws the same triangles in the same order.
 *
 * The carry: a triangle is set up (oriented, its edges, weights, colours
 * and plane found) in each band it touches, as its set-up (about 200
 * bytes) kept for every triangle would take far more RAM than the bins.
 * In a Gouraud frame drawn from its bins the bin memory past the pairs
 * keeps some from one band to the next: an unclipped triangle that takes
 * the colour plane (FXL_RASTER_AFFINE, fxl_config.h) and whose rows go on
 * into the next band keeps its plane's steps, the costly part of its
 * set-up, in a slot (FXL_RASTER_CARRY_BYTES(1) bytes), which the next
 * band reads instead of setting it up again (it only orients it, places
 * its edges at its first line and finds the plane's bases again). A slot
 * is held from the band that keeps it until the next band draws the
 * triangle, so a frame needs as many as there are such triangles kept at
 * once: about as many as cross a band edge (tools/bench/frame240.scene:
 * fewer bytes than its sort's byte a triangle, so no more memory than the
 * faster sort's). fxl_raster_bins_needed() counts them. Where too few slots fit, the triangles that find none are
 * set up again in each band: the same pixels, bit for bit, more time.
 * @param r     a renderer set up by fxl_raster_init()
 * @param bins  FXL_RASTER_BIN_BYTES() bytes, aligned for uint16_t, or NULL
 * @param bytes the size of bins in bytes
 * @return #FXL_OK, #FXL_ERR_NULL (r NULL; nothing changed) */
fxl_status fxl_raster_set_bins(fxl_raster *r, uint16_t *bins, size_t bytes);

/** The bin memory the last frame drawn needed, in bytes:
 * FXL_RASTER_BIN_BYTES() of its (triangle, band) pairs, with at most 127
 * bands plus a byte a triangle rounded up to pairs (the faster sort,
 * FXL_RASTER_BIN_BYTES(pairs + (triangles + 1) / 2, bands)), or when more,
 * in a Gouraud frame, with the carry slots it would hold at once were
 * every one free (FXL_RASTER_BIN_BYTES(pairs, bands) +
 * FXL_RASTER_CARRY_BYTES(slots): the slots a frame drawn from these bins
 * needs), whether or not the renderer's bins were large enough to use
 * (the pairs alone are enough to use them) or held any slot; a frame
 * ended by its flush counts no slot. Counted when the renderer had
 * bin memory for at least the band starts (FXL_RASTER_BIN_BYTES(0, bands))
 * and the frame had at most 65,535 triangles; else (and before the first
 * frame) 0. Draw a frame once with generous bins, on the host (`host_sim
 * render --stats`) or the target, to size a firmware's.
 * @param r a renderer set up by fxl_raster_init() (NULL: 0)
 * @return the bytes, or 0 */
size_t fxl_raster_bins_needed(const fxl_raster *r);

/** Bytes of a vertex cache of `entries` entries (fxl_raster_set_vertex_cache();
 * 56 bytes an entry).
 * @param entries entries of the cache (a power of two is used in full)
 * @return the size as a size_t */
#define FXL_RASTER_VCACHE_BYTES(entries)                                   \
    ((size_t)(entries) * sizeof(fxl_raster_vcache_entry))

/** Gives a FXL_VERTICES_BAND renderer a vertex cache: the caller's memory
 * (aligned for uint32_t, kept until the next call; scratch, cleared by
 * every fxl_raster_draw()), of which the largest power of two of entries
 * that fits is used (FXL_RASTER_VCACHE_BYTES(); fewer than one: none).
 * A vertex placed (and lit) for one triangle is kept, direct-mapped by its
 * index, for the next triangles that share it in the frame, which then
 * copy it instead of transforming and lighting it again: the same pixels,
 * less time; docs/bench.md measures 128 entries. Used by the objects
 * drawn that way: all with FXL_VERTICES_BAND; with FXL_VERTICES_FRAME only
 * those whose records would need four colours (see fxl_raster_vertex).
 * @param r     a renderer set up by fxl_raster_init()
 * @param cache FXL_RASTER_VCACHE_BYTES(entries) bytes, or NULL: none
 * @param bytes the size of cache in bytes
 * @return #FXL_OK, #FXL_ERR_NULL (r NULL; nothing changed) */
fxl_status fxl_raster_set_vertex_cache(fxl_raster *r, void *cache,
                                       size_t bytes);

/** Renders one frame of `count` objects, each lit by its own `program` or
 * else by `prog`, and hands each band to flush(user, 0, y0, width - 1, y1,
 * pixels), top band first (in two-buffer mode, see
 * fxl_raster_set_second_buffer(), returning while the last band may still
 * be in transfer).
 * Returns 0 when the whole frame was flushed; a negative fxl_status before
 * any flush for bad arguments (FXL_ERR_NULL; FXL_ERR_RANGE for a vertex
 * count outside 1..65536 or an index >= vertex_count; FXL_ERR_PROGRAM for
 * a program, `prog` or an object's, not compiled by fxl_compile() of this
 * build); or the nonzero value
 * flush returned, which ends the frame (return a positive value from flush
 * to tell an abort from an error).
 * @param r       a renderer set up by fxl_raster_init()
 * @param prog    the compiled lighting program (eye-space lights) of every
 *                object whose `program` is NULL; never NULL itself
 * @param objects count objects; each one's `work` array is written
 * @param count   number of objects (0: a frame of background only)
 * @param flush   receives each finished band
 * @param user    passed to flush unchanged
 * @return 0, a negative ::fxl_status, or flush's nonzero return value */
int fxl_raster_draw(fxl_raster *r, const fxl_program *prog,
                    const fxl_raster_object *objects, size_t count,
                    fxl_flush_fn flush, void *user);

/* ---- two-buffer mode: overlapping the display transfer -------------------- */

/** Turns on two-buffer mode (fxl_display.h): pixels2 is a second colour
 * band of FXL_RASTER_BAND_BYTES (aligned for uint16_t). While flush sends
 * one band (by DMA), fxl_raster_draw() draws the next into the other
 * buffer. Each band handed to flush must be ended by one call of
 * fxl_raster_flush_done(). Call it when no transfer is in flight (after
 * fxl_raster_init(), or after fxl_raster_flush_wait()). Errors:
 * FXL_ERR_NULL (r or pixels2), FXL_ERR_RANGE (a transfer in flight, or
 * pixels2 the first buffer); the renderer is then unchanged.
 * @param r         a renderer set up by fxl_raster_init()
 * @param pixels2   the second colour band (kept, owned by the caller)
 * @param wait      called in the renderer's wait loop, or NULL to spin
 * @param wait_user passed to wait unchanged
 * @return #FXL_OK, #FXL_ERR_NULL, #FXL_ERR_RANGE */
fxl_status fxl_raster_set_second_buffer(fxl_raster *r, void *pixels2,
                                        fxl_wait_fn wait, void *wait_user);

/** Two-buffer mode: the transfer of the band last handed to flush has
 * ended; its buffer is the renderer's again. Safe to call from an
 * interrupt handler (it only increments a volatile counter that nothing
 * else writes). A call with no transfer in flight is ignored.
 * @param r the renderer */
void fxl_raster_flush_done(fxl_raster *r);

/** Whether a band handed to flush is still in transfer (two-buffer mode;
 * always 0 in one-buffer mode).
 * @param r the renderer
 * @return 1 while a transfer is in flight, else 0 */
int fxl_raster_flush_busy(const fxl_raster *r);

/** Waits (calling the wait function) until no band is in transfer:
 * fxl_raster_draw() returns as soon as the last band is handed to flush,
 * so that the next frame's vertex pass overlaps its transfer; call this
 * before reusing the band buffers for anything else or re-initialising.
 * @param r the renderer */
void fxl_raster_flush_wait(const fxl_raster *r);

/* ---- pixel output (also used by drivers and tests) ------------------------ */

/** A Q16.16 channel in [0, 1] (clamped) to 8 bits, rounded to nearest.
 * @param c a channel, Q16.16 (saturated to [0, 1])
 * @return 0..255 */
uint8_t fxl_channel8(fxl_fixed c);

/** A Q16.16 colour (channels clamped to [0, 1]) to RGB565, each channel
 * rounded to nearest; with dither != 0 the 4x4 Bayer threshold of screen
 * pixel (x, y) replaces the rounding, so a 4x4 tile's average equals the
 * colour to within 1/32 of a 5-bit (1/64 of the 6-bit) step.
 * @param r      red, Q16.16 (saturated to [0, 1])
 * @param g      green, Q16.16 (saturated to [0, 1])
 * @param b      blue, Q16.16 (saturated to [0, 1])
 * @param dither nonzero: ordered dither instead of rounding
 * @param x      screen column (only its low 2 bits matter)
 * @param y      screen line (only its low 2 bits matter)
 * @return the RGB565 pixel: R in bits 15..11, G 10..5, B 4..0 */
uint16_t fxl_rgb565(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither, int x,
                    int y);

/** A Q16.16 colour (channels clamped to [0, 1]) to the 4-bit grey of
 * FXL_PIXEL_GRAY4: the luma Y = (77 R + 150 G + 29 B) / 256 (BT.601 weights
 * to 1/256; within 0.0015 of 0.299 R + 0.587 G + 0.114 B), kept to 1/65536,
 * times 15, rounded to nearest; with dither != 0 the 4x4 Bayer threshold of
 * screen pixel (x, y) replaces the rounding (a 4x4 tile's average is then
 * within 1/32 of a grey step of 15 Y).
 * @param r      red, Q16.16 (saturated to [0, 1])
 * @param g      green, Q16.16 (saturated to [0, 1])
 * @param b      blue, Q16.16 (saturated to [0, 1])
 * @param dither nonzero: ordered dither instead of rounding
 * @param x      screen column (only its low 2 bits matter)
 * @param y      screen line (only its low 2 bits matter)
 * @return the grey level, 0..15 */
uint8_t fxl_gray4(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither, int x,
                  int y);

/** A Q16.16 colour to the 1-bit pixel of FXL_PIXEL_MONO1: 1 (lit) when
 * fxl_gray4's luma Y is at least 1/2, or with dither != 0 when Y + the
 * Bayer threshold of screen pixel (x, y) reaches 1 (a 4x4 tile then lights
 * round(16 Y) pixels, to within one).
 * @param r      red, Q16.16 (saturated to [0, 1])
 * @param g      green, Q16.16 (saturated to [0, 1])
 * @param b      blue, Q16.16 (saturated to [0, 1])
 * @param dither nonzero: ordered dither instead of rounding
 * @param x      screen column (only its low 2 bits matter)
 * @param y      screen line (only its low 2 bits matter)
 * @return 0 or 1 */
int fxl_mono1(fxl_fixed r, fxl_fixed g, fxl_fixed b, int dither, int x, int y);

#ifdef __cplusplus
}
#endif

#endif /* FXL_RASTER_H */
