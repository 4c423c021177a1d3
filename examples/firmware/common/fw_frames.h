/*
 * fw_frames.h - the const data a firmware draws from, all generated on the
 * host from the board's scene files (mk/firmware.mk), one scene a frame:
 *   NAME_mesh       `host_sim mesh` of frame 0's scene (the frames differ
 *                   only in their model rotation, so one mesh serves all)
 *   NAME_program    `host_sim compile` of frame 0's scene: the compiled
 *                   lighting, const (flash); lights are in eye space, so
 *                   the rotation does not change it
 *   fw_frame_cfg[k], fw_frame_modelview[k]
 *                   frame k's renderer configuration and modelview
 *                   (tools/mcu/gen_frame of frame k's scene: what
 *                   `host_sim render` of that scene uses)
 *   fw_band, fw_depth, fw_work, fw_vcache, fw_vcache_bytes
 *                   the RAM the renderer needs (gen_frame of frame 0: the
 *                   band buffers, the per-vertex work array (one entry
 *                   with `vertices band`) and the vertex cache of
 *                   `vertex_cache N`, fw_vcache_bytes of it: 0 for none)
 */
#ifndef FW_FRAMES_H
#define FW_FRAMES_H

#include "fixlight/fixlight.h"
#include "fixlight/fxl_raster.h"

extern const unsigned fw_frame_count;
extern const fxl_raster_config *const fw_frame_cfg[];
extern const fxl_mat4 *const fw_frame_modelview[];
extern void *const fw_band;
extern uint16_t *const fw_depth;
extern fxl_raster_vertex *const fw_work;
extern fxl_raster_vcache_entry *const fw_vcache;
extern const unsigned long *const fw_vcache_bytes;

#endif
