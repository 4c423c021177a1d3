/* insncount: QEMU TCG plugin (API v1, QEMU 7.x; Debian 12 ships QEMU built with plugin
 * support but without the contrib plugins or qemu-plugin.h, so the few declarations needed
 * are written out below).
 *
 * Counts every executed guest instruction exactly (inline per-insn add; exact even when a
 * TB exits early). Each time execution reaches the marker address (default: the ELF symbol
 * "bench_mark"; or mark=0xADDR) it prints "MARK <n> <insns so far>" to stderr. The program
 * calls bench_mark() before/after a region; deltas of consecutive marks = insns in region.
 * At exit prints "TOTAL <insns>". Optional hist=on: per-mnemonic histogram of instructions
 * executed between odd and even marks (for a cycle cost model), printed at exit;
 * Each HIST line also gives taken= (times control did not fall through to the next insn) and
 * regs= (sum of register-list lengths, for push/pop/ldm/stm) for a cycle model (cyclemodel.py).
 * hwin=LO:HI restricts the histogram to region pairs LO..HI (1-based) and implies hist=on.
 * hist=region (fixlight addition): also one histogram per region pair, printed when the
 * region ends as "RHIST <pair> <mnemonic> <count> <taken> <regs>" lines (the cycle model
 * tools/mcu/cyclemodel.py turns each region's into estimated cycles). A taken branch is
 * charged to the branch when both it and its successor ran inside the region; regs counts
 * 32-bit registers moved (a d register in vpush/vpop/vldm/vstm counts as 2).
 * prof=on (fixlight addition): also counts instructions per function symbol inside the
 * same region pairs (hwin, default all) and prints "SYM <count> <name>" lines at exit.
 *
 *   qemu-system-arm ... -plugin ./insncount.so[,mark=0x1234][,hist=on]
 */
#include <stdint.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef uint64_t qemu_plugin_id_t;
typedef struct {
    const char *target_name;
    struct { int min; int cur; } version;
    bool system_emulation;
    union { struct { int smp_vcpus; int max_vcpus; } system; };
} qemu_info_t;
struct qemu_plugin_tb; struct qemu_plugin_insn;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn *insn, enum qemu_plugin_op op,
                                                void *ptr, uint64_t imm);
size_t qemu_plugin_insn_size(const struct qemu_plugin_insn *insn);
const void *qemu_plugin_insn_data(const struct qemu_plugin_insn *insn);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *insn);
const char *qemu_plugin_insn_symbol(const struct qemu_plugin_insn *insn);
char *qemu_plugin_insn_disas(const struct qemu_plugin_insn *insn);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void *userdata);
void qemu_plugin_outs(const char *string);
__attribute__((visibility("default"))) int qemu_plugin_version = 1;

static uint64_t insns;          /* single vCPU (M-profile / rv32 boards): no locking needed */
static uint64_t marks;
static uint64_t mark_addr = 0;  /* 0: use symbol name */
static const char *mark_sym = "bench_mark";
static bool hist;
static bool hist_region;        /* hist=region: per-pair histograms too */

/* histogram: one counter per distinct mnemonic, counting only inside odd..even mark windows */
#define MAXM 512
typedef struct { char name[24]; uint64_t n, taken, regs; uint64_t rn, rtaken, rregs; } hent;
typedef struct { int slot; int nregs; uint64_t va, end; } iinfo;   /* per translated insn */
static iinfo *prev_ii;          /* last executed insn (histogram mode) -> taken-branch detection */
static hent H[MAXM];
static int nH;
static uint64_t in_region;      /* 1 while between mark 2k+1 and 2k+2 */
static uint64_t hlo = 1, hhi = ~0ull; /* hwin=LO:HI: only histogram region pairs LO..HI (1-based) */

/* prof=on: per-symbol counters (inline adds, always counting), snapshotted at region edges */
#define MAXS 2048
static bool prof;
static const char *sym_name[MAXS];
static uint64_t sym_now[MAXS], sym_start[MAXS], sym_acc[MAXS];
static int nsym;
static int sym_slot(const char *s)
{
    if (!s) s = "?";
    for (int k = 0; k < nsym; k++) if (!strcmp(sym_name[k], s)) return k;
    if (nsym == MAXS) return MAXS - 1;
    sym_name[nsym] = strdup(s);
    return nsym++;
}

static void on_mark(unsigned int vcpu, void *ud)
{
    (void)vcpu; (void)ud;
    char buf[160];
    marks++;
    snprintf(buf, sizeof buf, "MARK %llu %llu\n", (unsigned long long)marks, (unsigned long long)insns);
    qemu_plugin_outs(buf);
    uint64_t pair = (marks + 1) / 2;
    bool was = in_region;
    in_region = (marks & 1) && pair >= hlo && pair <= hhi;
    if (prof && in_region && !was) memcpy(sym_start, sym_now, sizeof sym_now[0] * (size_t)nsym);
    if (prof && was && !in_region) for (int k = 0; k < nsym; k++) sym_acc[k] += sym_now[k] - sym_start[k];
    if (hist_region && was && !in_region) {  /* the region of pair `pair` has ended */
        for (int k = 0; k < nH; k++) if (H[k].rn) {
            snprintf(buf, sizeof buf, "RHIST %llu %s %llu %llu %llu\n", (unsigned long long)pair, H[k].name,
                     (unsigned long long)H[k].rn, (unsigned long long)H[k].rtaken, (unsigned long long)H[k].rregs);
            qemu_plugin_outs(buf);
            H[k].rn = H[k].rtaken = H[k].rregs = 0;
        }
    }
}
static void on_insn_hist(unsigned int vcpu, void *ud)
{
    (void)vcpu;
    iinfo *ii = ud;
    static bool prev_in;        /* the previous insn ran inside a region */
    if (prev_ii && prev_ii->end != ii->va && in_region && prev_in) { /* control did not fall through */
        H[prev_ii->slot].taken++; H[prev_ii->slot].rtaken++;
    }
    prev_ii = ii;
    prev_in = in_region;
    if (in_region) {
        H[ii->slot].n++; H[ii->slot].regs += ii->nregs;
        H[ii->slot].rn++; H[ii->slot].rregs += ii->nregs;
    }
}
static int target_arm;
static int hist_slot(const struct qemu_plugin_insn *insn, int *nregs)
{
    char *d = qemu_plugin_insn_disas(insn), m[24], *p = d;
    int i = 0;
    if (p && !target_arm) {   /* riscv disas is "<hex opcode>  <mnemonic> ...": skip the hex */
        while (*p && *p != ' ' && *p != '\t') p++;
        while (*p == ' ' || *p == '\t') p++;
    }
    while (p && p[i] && p[i] != ' ' && p[i] != '\t' && i < 23) { m[i] = p[i]; i++; }
    m[i] = 0;
    *nregs = 0;   /* registers in a {list} (push/pop/ldm/stm/vpush...): ranges r4-r7 count as 4, */
    const char *b = d ? strchr(d, '{') : NULL;  /* a d register as two 32-bit transfers */
    if (b) {
        int lo = -1, w = 1;
        for (const char *c = b + 1; *c && *c != '}'; c++) {
            if ((*c == 'r' || *c == 's' || *c == 'd') && c[1] >= '0' && c[1] <= '9') {
                w = *c == 'd' ? 2 : 1; lo = atoi(c + 1); *nregs += w;
            }
            else if (*c == '-' && (c[1] == 'r' || c[1] == 's' || c[1] == 'd') && lo >= 0) { *nregs += (atoi(c + 2) - lo) * w; lo = -1; c++; }
            else if (!strncmp(c, "lr", 2) || !strncmp(c, "pc", 2) || !strncmp(c, "ip", 2) || !strncmp(c, "fp", 2) || !strncmp(c, "sl", 2) || !strncmp(c, "sb", 2)) { (*nregs)++; c++; }
        }
    }
    free(d);
    for (int k = 0; k < nH; k++) if (!strcmp(H[k].name, m)) return k;
    if (nH == MAXM) return MAXM - 1;
    strcpy(H[nH].name, m);
    return nH++;
}
/* QEMU 7.2 may report 4 bytes for a 16-bit Thumb insn at the end of a TB (it peeked at the
   next halfword), so decode the length from the opcode bits instead. */
static uint64_t real_size(const struct qemu_plugin_insn *insn)
{
    const uint8_t *d = qemu_plugin_insn_data(insn);
    size_t sz = qemu_plugin_insn_size(insn);
    if (target_arm && sz >= 2) { uint16_t h = d[0] | (d[1] << 8); return (h >> 11) >= 0x1d ? 4 : 2; }
    if (!target_arm && sz >= 2) return (d[0] & 3) == 3 ? 4 : 2;   /* riscv */
    return sz;
}
static void tb_trans(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    size_t n = qemu_plugin_tb_n_insns(tb);
    for (size_t i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t va = qemu_plugin_insn_vaddr(insn);
        bool is_mark;
        if (mark_addr) is_mark = (va == mark_addr);
        else { const char *s = qemu_plugin_insn_symbol(insn); is_mark = s && !strcmp(s, mark_sym) && i == 0; }
        if (is_mark)  /* registered before the inline add: reports insns executed *before* this one */
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS, NULL);
        if (hist) {
            iinfo *ii = calloc(1, sizeof *ii);
            ii->slot = hist_slot(insn, &ii->nregs); ii->va = va; ii->end = (i + 1 < n) ? qemu_plugin_insn_vaddr(qemu_plugin_tb_get_insn(tb, i + 1))
                                  : va + real_size(insn);
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_insn_hist, QEMU_PLUGIN_CB_NO_REGS, ii);
        }
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &insns, 1);
        if (prof)
            qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64,
                                                       &sym_now[sym_slot(qemu_plugin_insn_symbol(insn))], 1);
    }
}
static int cmp(const void *a, const void *b)
{
    uint64_t x = ((const hent *)a)->n, y = ((const hent *)b)->n;
    return x < y ? 1 : x > y ? -1 : 0;
}
static void at_exit(qemu_plugin_id_t id, void *ud)
{
    (void)id; (void)ud;
    char buf[128];
    if (hist) {
        qsort(H, nH, sizeof H[0], cmp);
        for (int k = 0; k < nH; k++) if (H[k].n) {
            snprintf(buf, sizeof buf, "HIST %-10.23s %llu taken=%llu regs=%llu\n", H[k].name, (unsigned long long)H[k].n,
                     (unsigned long long)H[k].taken, (unsigned long long)H[k].regs);
            qemu_plugin_outs(buf);
        }
    }
    if (prof)
        for (int k = 0; k < nsym; k++) if (sym_acc[k]) {
            snprintf(buf, sizeof buf, "SYM %llu %s\n", (unsigned long long)sym_acc[k], sym_name[k]);
            qemu_plugin_outs(buf);
        }
    snprintf(buf, sizeof buf, "TOTAL %llu\n", (unsigned long long)insns);
    qemu_plugin_outs(buf);
}
__attribute__((visibility("default")))
int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv)
{
    target_arm = info && info->target_name && !strncmp(info->target_name, "arm", 3);  /* M-profile: Thumb only */
    for (int i = 0; i < argc; i++) {
        if (!strncmp(argv[i], "mark=", 5)) {
            const char *v = argv[i] + 5;
            if (v[0] == '0' && (v[1] == 'x' || v[1] == 'X')) mark_addr = strtoull(v, NULL, 16) & ~1ull;
            else mark_sym = strdup(v);
        } else if (!strncmp(argv[i], "hwin=", 5)) {
            char *e; hlo = strtoull(argv[i] + 5, &e, 10); hhi = (*e == ':') ? strtoull(e + 1, NULL, 10) : hlo;
            hist = true;
        } else if (!strcmp(argv[i], "hist=on") || !strcmp(argv[i], "hist=true")) hist = true;
        else if (!strcmp(argv[i], "hist=region")) hist = hist_region = true;
        else if (!strcmp(argv[i], "prof=on")) prof = true;
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, tb_trans);
    qemu_plugin_register_atexit_cb(id, at_exit, NULL);
    return 0;
}
