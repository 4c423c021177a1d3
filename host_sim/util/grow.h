/*
 * grow.h - the growable arrays of the host code (meshes, OBJ files): one
 * rule for how an array grows, so every reader runs out of memory the same
 * way (a clean -1, the old array still there to free) instead of wrapping
 * a size.
 */
#ifndef HOST_UTIL_GROW_H
#define HOST_UTIL_GROW_H

#include <stddef.h>

/* Makes *p (realloc'd, *cap elements of elem bytes; NULL and 0 at first)
 * hold at least need elements, doubling the capacity (from 64), so adding
 * one element at a time costs O(1) on average. Returns 0, or -1 when out
 * of memory or when the byte count would not fit in size_t; *p and *cap
 * are then unchanged. */
int grow_array(void **p, size_t *cap, size_t need, size_t elem);

#endif
