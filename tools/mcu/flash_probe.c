/*
 * flash_probe.c - the smallest firmware that lights vertices with one
 * const program from `host_sim compile` (tools/mcu/size.sh, `make size`):
 * it calls the program's own entry, NAME_shade_batch (the kernel
 * fxl_compile chose for it), so that with -ffunction-sections
 * -fdata-sections and -Wl,--gc-sections the image holds only what that
 * kernel needs. Built twice, with and without the call (-DPROBE_CALL=0:
 * the same image keeping the program's data but no fixlight code); the
 * difference of the two sizes is the fixlight flash of the firmware.
 * -DPROBE_CALL=2 calls the generic fxl_shade_batch instead (all kernels).
 * Nothing runs: the images are only measured.
 */
#include "fixlight/fixlight.h"

#ifndef PROBE_CALL
#define PROBE_CALL 1
#endif

extern const fxl_program probe_program;
extern const fxl_shade_batch_fn probe_shade_batch;

/* volatile: the compiler cannot fold the arrays away */
static volatile fxl_vec3 pos[4], nrm[4];
static fxl_color out[4];

int main(void);
int main(void)
{
#if PROBE_CALL == 2 /* the generic entry: it dispatches to every kernel */
    return (int)fxl_shade_batch(&probe_program, 4, (const fxl_vec3 *)pos,
                                (const fxl_vec3 *)nrm, 0, out, 0);
#elif PROBE_CALL
    return (int)probe_shade_batch(&probe_program, 4, (const fxl_vec3 *)pos,
                                  (const fxl_vec3 *)nrm, 0, out, 0);
#else
    /* the program's data stays in the image (it is not fixlight code) */
    const volatile uint32_t *m = &probe_program.magic;
    (void)pos;
    (void)nrm;
    return (int)(*m + (uint32_t)out[0].r);
#endif
}
