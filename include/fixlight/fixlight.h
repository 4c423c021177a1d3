/*
 * fixlight.h - everything a firmware engineer includes.
 * Q16.16 fixed-point OpenGL 2.1 fixed-function lighting; see fxl_light.h.
 */
#ifndef FIXLIGHT_H
#define FIXLIGHT_H

#include "fxl_config.h"
#include "fxl_fixed.h"
#include "fxl_light.h"
#include "fxl_display.h"

#endif
