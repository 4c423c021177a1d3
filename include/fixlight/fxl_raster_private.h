/**
 * @file fxl_raster_private.h
 * @brief The layout of a renderer (private).
 *
 * Included by fxl_raster.h so that sizeof(fxl_raster) is known to the
 * firmware (a renderer is a static or stack object); nothing outside the
 * library reads these fields, and they change between versions.
 */
#ifndef FXL_RASTER_PRIVATE_H
#define FXL_RASTER_PRIVATE_H

#include <stdint.h>

/** One entry of the FXL_VERTICES_BAND vertex cache
 * (fxl_raster_set_vertex_cache()): a placed, perhaps lit, vertex. Internal
 * layout, subject to change: read nothing from it. */
typedef struct {
    fxl_raster_vertex v; /**< placed; lit when v.pad is 1 */
    /** with separate specular, two-sided, cull 0: the back primary and
     * secondary colours (v.col has the front ones) */
    uint16_t back[2][3];
    fxl_vec3 eye;        /**< its eye position */
    uint32_t key;        /**< object number << 16 | index; all ones: empty */
} fxl_raster_vcache_entry;

/** A renderer: a configuration and its two band buffers (fxl_raster_init()).
 * Internal layout, subject to change: read nothing from it. */
typedef struct {
    fxl_raster_config cfg; /**< the checked configuration */
    void *pixels;      /**< the colour band being drawn: bufs[cur] */
    void *bufs[2];     /**< the colour bands; bufs[1] 0: one-buffer mode */
    uint16_t *depth;   /**< depth band, cfg.width * cfg.band_height */
    fxl_wait_fn wait;  /**< two-buffer mode: called while waiting, or 0 */
    void *wait_user;   /**< passed to wait */
    /** bands handed to flush in two-buffer mode (written by
     * fxl_raster_draw only) */
    uint32_t issued;
    /** transfers ended (written by fxl_raster_flush_done only, e.g. from
     * an interrupt): a band is in transfer while done != issued */
    volatile uint32_t done;
    uint8_t cur;       /**< the buffer the next band is drawn into */
    /** the background as one pixel of the band: its FXL_PIXEL_BYTES(cfg.format)
     * bytes as they lie in the band buffer (the rest zero); GRAY4, MONO1:
     * one byte of background pixels only */
    uint8_t bg[4];
    /** bin memory (fxl_raster_set_bins()), or 0: the frame's triangles
     * sorted by band once per frame */
    uint16_t *bins;
    size_t bin_bytes;  /**< its size in bytes */
    /** the bin bytes the last frame needed (fxl_raster_bins_needed()) */
    size_t bins_needed;
    /** the vertex cache (fxl_raster_set_vertex_cache()), or 0 */
    fxl_raster_vcache_entry *vcache;
    uint32_t vcache_mask; /**< its entries - 1 (entries: a power of two) */
} fxl_raster;

#endif /* FXL_RASTER_PRIVATE_H */
