#!/usr/bin/env python3
"""raster_seeds.py - writes the seed corpus of tests/fuzz/fuzz_raster.c
(tests/fuzz/corpus/raster/) and its hand-made regression inputs
(tests/fuzz/regressions/raster/): byte strings in the order the harness
reads them. Deterministic; run from the repository root:
    python3 tests/fuzz/raster_seeds.py
"""
import random
import struct

def u8(v): return bytes([v & 0xff])
def u16(v): return struct.pack('<H', v & 0xffff)
def u32(v): return struct.pack('<I', v & 0xffffffff)
def raw32(v): return u8(64) + u32(v)                 # any32(): a raw value
def units(v): return u8(5) + u16(int(v))           # coord(): v (int16) units
def small_int(v): return u8(4) + u8(v + 10)        # coord(): -10..10
ZERO = u8(0)                                       # coord()/colour(): 0
ONE = u8(1)                                        # colour(): 1.0
CUBE = [0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
        3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5]

def perspective():
    # kind 0: f/aspect, f = 1/tan(20 deg), (n+f)/(n-f) and 2nf/(n-f) of
    # n = 0.5, f = 100 (gluPerspective 40 0.5 100)
    return u8(0) + u32(180054) + u32(180054) + u32(659) + u32(65864)

def one_light(shininess=20, separate=0, emission=None, two_side=0):
    b = u8(1)                                   # one light
    b += u8(1) + ZERO + small_int(1) + small_int(1) + ZERO  # directional
    b += ONE * 4 + ONE * 4                      # diffuse, specular 1
    mats = [ZERO, ZERO, ZERO, ZERO]             # ambient diffuse specular emission
    if emission is not None:
        mats[3] = u8(1 | (2 << 1)) + b''.join(
            u8(2) + u16(int(emission * 65536)) for _ in range(3)) + ONE
    b += b''.join(mats)
    b += u32(shininess << 16)
    b += u8(two_side | (separate << 2)) + ZERO
    return b

def cube_object(half, scale_q16, tz):
    # flags 0x4a: normals = positions, no colours, no bad argument
    b = u8(0x4a) + u8(7) + u8(12)
    for i in range(8):
        x = half if i in (1, 2, 5, 6) else -half
        y = half if i in (2, 3, 6, 7) else -half
        z = half if i >= 4 else -half
        b += units(x) + units(y) + units(z) + ZERO * 4
    b += b''.join(u8(i) for i in CUBE)
    b += u8(1) + raw32(scale_q16) + ZERO + ZERO + small_int(tz)
    return b

def frame(mode, w, h, bh):
    return u8(mode) + u8(w - 1) + u8(h - 1) + u16(bh - 1) + ZERO * 3

def write(path, data):
    with open(path, 'wb') as f:
        f.write(data)

# a cube at the edge of the range: `mesh cube 30000`, `model_scale 2.5`, `shading pixel`,
# `cull 0` (eye coordinates saturate; the per-pixel step overflowed)
for d, name, mode in (('regressions', 'span-step-overflow-pixel', 0x11),
                      ('corpus', 'span-step-saturated-gouraud565', 0x0d)):
    write('tests/fuzz/%s/raster/%s' % (d, name),
          frame(mode, 64, 64, 16) + perspective() + one_light() + u8(0) +
          cube_object(15000, 163840, -5) + u8(255))

# seeds: a unit cube seen from 5 units in each mode and format, a
# separate-specular one, and random inputs
seeds = {}
for mode in range(0x00, 0x80, 0x05):
    seeds['cube-mode%02x' % mode] = (frame(mode | 1, 48, 40, 1 + mode % 40) +
        perspective() + one_light(separate=mode & 1, two_side=(mode >> 1) & 1) +
        u8(0) + cube_object(1, 65536, -5) + u8(255))
seeds['separate-specular'] = (frame(0x09, 64, 64, 7) + perspective() +
    one_light(separate=1, emission=0.6) + u8(0) + cube_object(1, 65536, -4) +
    u8(255))
rng = random.Random(16)
for i in range(16):
    seeds['random%02d' % i] = bytes(rng.randrange(256)
                                    for _ in range(rng.randrange(64, 1024)))
for name, data in seeds.items():
    write('tests/fuzz/corpus/raster/' + name, data)
