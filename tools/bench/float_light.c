/* float_light.c - see float_light.h. */
#include <math.h>
#include "float_light.h"

static float f(fxl_fixed v) { return (float)v / 65536.0f; }
static float clamp01(float v) { return v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v; }

static void unit(float v[3])
{
    float l = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0.0f) { v[0] /= l; v[1] /= l; v[2] /= l; }
}

void flt_setup(flt_scene *s, const fxl_state *st)
{
    unsigned i, fc, c;
    const fxl_fixed *acs = &st->model_ambient.r;
    s->two_side = st->two_side;
    s->local_viewer = st->local_viewer;
    s->separate = st->separate_specular;
    for (fc = 0; fc < 2; fc++) {
        const fxl_material *m = &st->material[fc];
        const fxl_fixed *e = &m->emission.r, *a = &m->ambient.r;
        for (c = 0; c < 3; c++)
            s->base[fc][c] = f(e[c]) + f(a[c]) * f(acs[c]);
        s->alpha[fc] = clamp01(f(m->diffuse.a));
        s->shin[fc] = f(m->shininess);
    }
    s->nlights = 0;
    for (i = 0; i < FXL_MAX_LIGHTS; i++) {
        const fxl_light *L = &st->light[i];
        flt_light *o = &s->l[s->nlights];
        float any = 0.0f;
        if (!L->enabled)
            continue;
        o->positional = L->position.w != 0;
        o->pos[0] = f(L->position.x); o->pos[1] = f(L->position.y); o->pos[2] = f(L->position.z);
        if (o->positional) {
            float w = f(L->position.w);
            o->pos[0] /= w; o->pos[1] /= w; o->pos[2] /= w;
        } else {
            unit(o->pos);
            o->half[0] = o->pos[0]; o->half[1] = o->pos[1]; o->half[2] = o->pos[2] + 1.0f;
            unit(o->half);
        }
        o->k[0] = f(L->attenuation[0]); o->k[1] = f(L->attenuation[1]); o->k[2] = f(L->attenuation[2]);
        o->att = o->positional && (o->k[1] != 0.0f || o->k[2] != 0.0f);
        o->inv_k0 = o->positional && !o->att ? 1.0f / o->k[0] : 1.0f;
        o->spot = L->spot_cutoff != 180 * 65536;
        o->spot_dir[0] = f(L->spot_direction.x); o->spot_dir[1] = f(L->spot_direction.y); o->spot_dir[2] = f(L->spot_direction.z);
        unit(o->spot_dir);
        o->spot_cos = cosf(f(L->spot_cutoff) * 3.14159265f / 180.0f);
        o->spot_exp = f(L->spot_exponent);
        o->spot_pow = o->spot_exp != 0.0f;
        o->spec = 0;
        for (fc = 0; fc < 2; fc++) {
            const fxl_material *m = &st->material[fc];
            for (c = 0; c < 3; c++) {
                o->amb[fc][c] = f((&m->ambient.r)[c]) * f((&L->ambient.r)[c]);
                o->dif[fc][c] = f((&m->diffuse.r)[c]) * f((&L->diffuse.r)[c]);
                o->spe[fc][c] = f((&m->specular.r)[c]) * f((&L->specular.r)[c]);
                if (o->spe[fc][c] != 0.0f) o->spec = 1;
                any += fabsf(o->amb[fc][c]) + fabsf(o->dif[fc][c]) + fabsf(o->spe[fc][c]);
            }
        }
        if (any != 0.0f)
            s->nlights++;
    }
}

void flt_shade(const flt_scene *s, const float p[3], const float n_in[3], float front[4], float back[4])
{
    float n[3], v[3], col[2][3], spc[2][3];
    int i, fc, c, nf = s->two_side ? 2 : 1;
    float nl = n_in[0] * n_in[0] + n_in[1] * n_in[1] + n_in[2] * n_in[2];
    float inv = nl > 0.0f ? 1.0f / sqrtf(nl) : 0.0f;
    n[0] = n_in[0] * inv; n[1] = n_in[1] * inv; n[2] = n_in[2] * inv;
    if (s->local_viewer) {
        v[0] = -p[0]; v[1] = -p[1]; v[2] = -p[2];
        unit(v);
    } else {
        v[0] = 0.0f; v[1] = 0.0f; v[2] = 1.0f;
    }
    for (fc = 0; fc < nf; fc++)
        for (c = 0; c < 3; c++) { col[fc][c] = s->base[fc][c]; spc[fc][c] = 0.0f; }
    for (i = 0; i < s->nlights; i++) {
        const flt_light *L = &s->l[i];
        float l[3], h[3], att = L->inv_k0;
        if (L->positional) {
            float d2, d;
            l[0] = L->pos[0] - p[0]; l[1] = L->pos[1] - p[1]; l[2] = L->pos[2] - p[2];
            d2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
            d = sqrtf(d2);
            if (d > 0.0f) { l[0] /= d; l[1] /= d; l[2] /= d; }
            if (L->att)
                att = 1.0f / (L->k[0] + L->k[1] * d + L->k[2] * d2);
        } else {
            l[0] = L->pos[0]; l[1] = L->pos[1]; l[2] = L->pos[2];
        }
        if (L->spot) {
            float sc = -(l[0] * L->spot_dir[0] + l[1] * L->spot_dir[1] + l[2] * L->spot_dir[2]);
            if (sc < L->spot_cos)
                continue;
            if (L->spot_pow)
                att *= powf(sc, L->spot_exp);
        }
        if (L->spec) {
            if (!L->positional && !s->local_viewer) {
                h[0] = L->half[0]; h[1] = L->half[1]; h[2] = L->half[2];
            } else {
                h[0] = l[0] + v[0]; h[1] = l[1] + v[1]; h[2] = l[2] + v[2];
                unit(h);
            }
        }
        for (fc = 0; fc < nf; fc++) {
            float sg = fc ? -1.0f : 1.0f;
            float ndl = sg * (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]);
            for (c = 0; c < 3; c++)
                col[fc][c] += att * L->amb[fc][c];
            if (ndl > 0.0f) {
                for (c = 0; c < 3; c++)
                    col[fc][c] += att * ndl * L->dif[fc][c];
                if (L->spec) {
                    float ndh = sg * (n[0] * h[0] + n[1] * h[1] + n[2] * h[2]), sp;
                    if (ndh > 0.0f)
                        sp = powf(ndh, s->shin[fc]);
                    else
                        sp = s->shin[fc] == 0.0f ? 1.0f : 0.0f;
                    sp *= att;
                    for (c = 0; c < 3; c++)
                        spc[fc][c] += sp * L->spe[fc][c];
                }
            }
        }
    }
    for (fc = 0; fc < nf; fc++) {
        float *o = fc ? back : front;
        for (c = 0; c < 3; c++)
            o[c] = s->separate ? clamp01(clamp01(col[fc][c]) + clamp01(spc[fc][c])) : clamp01(col[fc][c] + spc[fc][c]);
        o[3] = s->alpha[fc];
    }
}
