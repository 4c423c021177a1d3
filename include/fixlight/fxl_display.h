/**
 * @file fxl_display.h
 * @brief How rendered pixels leave the renderer: a flush callback over a
 * partial (band) buffer, in the style of LVGL's display drivers.
 *
 * The renderer fills a band of whole lines and calls flush once per band
 * with the inclusive rectangle (x0, y0) .. (x1, y1) it covers; `pixels` holds
 * (x1 - x0 + 1) * (y1 - y0 + 1) pixels row by row, in the frame's pixel
 * format. The buffer belongs to the renderer and is reused for the next band
 * as soon as flush returns: a driver that sends it by DMA copies it or
 * waits for the transfer before returning.
 */
#ifndef FXL_DISPLAY_H
#define FXL_DISPLAY_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Pixel format of a frame and of its band buffer. */
typedef enum {
    FXL_PIXEL_RGB888 = 0, /**< 3 bytes a pixel: R, G, B (8 bits each) */
    FXL_PIXEL_RGB565 = 1  /**< one uint16_t a pixel, native byte order:
                             R in bits 15..11, G 10..5, B 4..0 */
} fxl_pixel_format;

/** Receives one finished band of pixels (see the file description).
 * @param user   the `user` pointer given to fxl_raster_draw(), unchanged
 * @param x0     left column of the band, inclusive (0)
 * @param y0     top line of the band, inclusive
 * @param x1     right column, inclusive (frame width - 1)
 * @param y1     bottom line, inclusive (y1 - y0 + 1 <= band height)
 * @param pixels (x1 - x0 + 1) * (y1 - y0 + 1) pixels row by row, in the
 *               frame's ::fxl_pixel_format; valid only until flush returns
 * @return 0 to continue, nonzero to abort the frame (the renderer returns
 * that value). */
typedef int (*fxl_flush_fn)(void *user, int x0, int y0, int x1, int y1,
                            const void *pixels);

#ifdef __cplusplus
}
#endif

#endif
