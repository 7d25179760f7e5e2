/* insn-count: a QEMU TCG plugin that counts executed guest instructions exactly, in total and
 * between markers (see embedded/fw.h).
 *
 *   qemu-system-arm ... -plugin build/embedded/insn-count.so,begin=0x..,end=0x..,pause=0x..,
 *                        resume=0x..,out=FILE
 *
 * Every instruction gets an inline 64-bit add at translation (not a per-block add, which would
 * overcount a block left early by an exception); the markers get a callback on their first
 * instruction. At each `end` the plugin writes "window N" (instructions from `begin` to `end`,
 * minus those between `pause` and `resume`), and at exit "total N", one line each, to FILE (or to
 * QEMU's log with -d plugin when out= is not given). Addresses are those of `nm` (a Thumb bit is
 * ignored). Only one vCPU is supported, which is what the MPS2 and virt boards run here.
 *
 * cycles=m0plus also estimates Cortex-M0+ cycles with the instruction timings of the Cortex-M0+
 * Technical Reference Manual (single-cycle multiplier, zero-wait-state memory): 1 cycle for data
 * processing and MULS, 2 for loads and stores, 1+N for LDM/STM/PUSH/POP of N registers (3+N for POP
 * with PC), 2 for B, BX, BLX and writes to PC, 3 for BL, 1 for a conditional branch not taken and 2
 * taken (taken-ness seen from the next block executed). Lines "cycles N" follow each "window N",
 * and "total_cycles N" follows "total N".
 *
 * profile=FILE also writes a flat profile of the counting windows (of the whole run if no begin=
 * is given): "COUNT SYMBOL" per function (the ELF symbol QEMU finds for each instruction's
 * address), most executed first. The profile is counted per translation block, so a block left
 * early by an exception counts whole: exact in practice (no exceptions inside the windows), while
 * the totals above are exact always.
 *
 * addrs=FILE writes the same windows' counts per instruction address instead: "ADDRESS COUNT"
 * (hex, decimal) in address order, for `addr2line` to turn into source lines (which lines of a
 * function its instructions go to; embedded/hot-lines.sh). Counted per translation block too.
 *
 * Debian ships no qemu-plugin.h, so the few declarations used are written out below from QEMU's
 * documented plugin API (docs/devel/tcg-plugins.rst, API version 1 as in QEMU 7.x). */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t;        /* only passed through */
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);

#define QEMU_PLUGIN_EXPORT __attribute__((visibility("default")))

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
uint64_t qemu_plugin_tb_vaddr(const struct qemu_plugin_tb *tb);
char *qemu_plugin_insn_disas(const struct qemu_plugin_insn *insn);
size_t qemu_plugin_insn_size(const struct qemu_plugin_insn *insn);
struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *insn);
const char *qemu_plugin_insn_symbol(const struct qemu_plugin_insn *insn);
void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn *insn, enum qemu_plugin_op op,
                                                void *ptr, uint64_t imm);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_vcpu_tb_exec_cb(struct qemu_plugin_tb *tb, qemu_plugin_vcpu_udata_cb_t cb,
                                          enum qemu_plugin_cb_flags flags, void *userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void *userdata);
void qemu_plugin_outs(const char *string);

QEMU_PLUGIN_EXPORT extern int qemu_plugin_version;
QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc,
                                           char **argv);
QEMU_PLUGIN_EXPORT int qemu_plugin_version = 1;

enum { MARK_BEGIN, MARK_END, MARK_PAUSE, MARK_RESUME, MARK_COUNT };
static const char *const mark_names[MARK_COUNT] = { "begin", "end", "pause", "resume" };
static uint64_t mark_addr[MARK_COUNT];
static int mark_set[MARK_COUNT];

static uint64_t total;           /* every executed instruction */
static uint64_t window_start, paused_at, excluded;
/* Cycle model: `cycles` gets each instruction's base cost inline; `taken` one more per taken
 * conditional branch. */
static int model_m0plus;
static uint64_t cycles, taken, pending_fallthrough;
static int pending_branch;
static uint64_t c_window_start, c_paused_at, c_excluded;
static int in_window, paused;
static FILE *out;

/* Flat profile: one counter per symbol name. */
#define PROFILE_MAX 8192
struct profile_entry { const char *name; uint64_t count; };
static struct profile_entry profile[PROFILE_MAX];
static size_t profile_used;
static char *profile_path;

static char *dup_string(const char *text)
{
    size_t n = strlen(text) + 1;
    char *copy = malloc(n);
    if (copy)
        memcpy(copy, text, n);
    return copy;
}

static uint64_t *profile_counter(const char *name)
{
    size_t i;
    if (!name)
        name = "(no symbol)";
    for (i = 0; i < profile_used; i++)
        if (strcmp(profile[i].name, name) == 0)
            return &profile[i].count;
    if (profile_used == PROFILE_MAX)
        return &profile[PROFILE_MAX - 1].count;   /* overflow bucket, named by its first user */
    profile[profile_used].name = dup_string(name);
    if (!profile[profile_used].name)
        profile[profile_used].name = "(out of memory)";
    return &profile[profile_used++].count;
}

/* Whether the profiles count now: inside a window (or no begin= given), not paused. */
static int profiling(void)
{
    return !(mark_set[MARK_BEGIN] && !in_window) && !paused;
}

/* Per instruction address (addrs=): the executions of each translation block, its addresses kept. */
struct tb_addrs {
    size_t n;
    uint64_t count;
    struct tb_addrs *next;   /* every block translated, for the report at exit */
    uint64_t pc[];
};
static struct tb_addrs *tb_addrs_all;
static char *addrs_path;

static void on_tb_addrs(unsigned int vcpu_index, void *userdata)
{
    (void)vcpu_index;
    if (!profiling())
        return;
    ((struct tb_addrs *)userdata)->count++;
}

struct addr_count { uint64_t pc, count; };
static int by_pc(const void *a, const void *b)
{
    uint64_t x = ((const struct addr_count *)a)->pc, y = ((const struct addr_count *)b)->pc;
    return x < y ? -1 : x > y ? 1 : 0;
}

/* one line per address, the blocks that hold it (a block may be translated again) summed */
static void write_addrs(void)
{
    size_t n = 0, k = 0;
    if (!addrs_path)
        return;
    for (const struct tb_addrs *t = tb_addrs_all; t; t = t->next)
        n += t->count ? t->n : 0;
    struct addr_count *all = malloc((n ? n : 1) * sizeof *all);
    FILE *f = fopen(addrs_path, "w");
    if (!all || !f) {
        perror(addrs_path);
        free(all);
        if (f) fclose(f);
        return;
    }
    for (const struct tb_addrs *t = tb_addrs_all; t; t = t->next)
        if (t->count)
            for (size_t i = 0; i < t->n; i++) all[k++] = (struct addr_count){ t->pc[i], t->count };
    qsort(all, n, sizeof *all, by_pc);
    for (size_t i = 0; i < n;) {
        uint64_t pc = all[i].pc, c = 0;
        for (; i < n && all[i].pc == pc; i++)
            c += all[i].count;
        fprintf(f, "%" PRIx64 " %" PRIu64 "\n", pc, c);
    }
    fclose(f);
    free(all);
}

/* Per translation block: runs of consecutive instructions of one symbol. */
#define TB_RUNS 8
struct tb_profile {
    int runs;
    uint64_t *counter[TB_RUNS];
    uint64_t insns[TB_RUNS];
};

static void on_tb_exec(unsigned int vcpu_index, void *userdata)
{
    const struct tb_profile *p = userdata;
    (void)vcpu_index;
    if (!profiling())
        return;
    for (int r = 0; r < p->runs; r++)
        *p->counter[r] += p->insns[r];
}

static int by_count(const void *a, const void *b)
{
    uint64_t x = ((const struct profile_entry *)a)->count, y = ((const struct profile_entry *)b)->count;
    return x < y ? 1 : x > y ? -1 : 0;
}

static void write_profile(void)
{
    FILE *f;
    if (!profile_path)
        return;
    f = fopen(profile_path, "w");
    if (!f) {
        perror(profile_path);
        return;
    }
    qsort(profile, profile_used, sizeof profile[0], by_count);
    for (size_t i = 0; i < profile_used; i++)
        if (profile[i].count)
            fprintf(f, "%" PRIu64 " %s\n", profile[i].count, profile[i].name);
    fclose(f);
}

static void emit(const char *key, uint64_t value)
{
    char line[64];
    snprintf(line, sizeof line, "%s %" PRIu64 "\n", key, value);
    if (out) {
        fputs(line, out);
        fflush(out);
    } else {
        qemu_plugin_outs(line);
    }
}

static void on_mark(unsigned int vcpu_index, void *userdata)
{
    int which = (int)(uintptr_t)userdata;
    uint64_t cyc = cycles + taken;
    (void)vcpu_index;
    switch (which) {
    case MARK_BEGIN:
        window_start = total;
        excluded = 0;
        c_window_start = cyc;
        c_excluded = 0;
        in_window = 1;
        paused = 0;
        break;
    case MARK_PAUSE:
        if (in_window && !paused) {
            paused_at = total;
            c_paused_at = cyc;
            paused = 1;
        }
        break;
    case MARK_RESUME:
        if (in_window && paused) {
            excluded += total - paused_at;
            c_excluded += cyc - c_paused_at;
            paused = 0;
        }
        break;
    case MARK_END:
        if (in_window) {
            if (paused) {
                excluded += total - paused_at;
                c_excluded += cyc - c_paused_at;
            }
            emit("window", total - window_start - excluded);
            if (model_m0plus)
                emit("cycles", cyc - c_window_start - c_excluded);
            in_window = 0;
            paused = 0;
        }
        break;
    }
}

/* Registers in a "{r4, r5, lr}" list. */
static unsigned reg_count(const char *ops)
{
    const char *p = strchr(ops, '{');
    unsigned n = 1;
    if (!p)
        return 1;
    for (; *p && *p != '}'; p++)
        n += *p == ',';
    return n;
}

/* Cortex-M0+ cycles of one instruction from its disassembly (see the top); *conditional is set for
 * a conditional branch, whose base cost is its not-taken cost. */
static uint64_t m0plus_cost(const char *dis, int *conditional)
{
    static const char *const cc[] = { "eq", "ne", "cs", "cc", "hs", "lo", "mi", "pl", "vs", "vc",
                                      "hi", "ls", "ge", "lt", "gt", "le" };
    char m[16];
    const char *ops;
    size_t n = 0;
    *conditional = 0;
    while (dis[n] && dis[n] != ' ' && n < sizeof m - 1) {
        m[n] = dis[n];
        n++;
    }
    m[n] = '\0';
    ops = dis + n;
    while (*ops == ' ')
        ops++;
    if (n > 2 && (m[n - 2] == '.') )   /* .n / .w width suffixes */
        m[n - 2] = '\0';
    if (strncmp(m, "ldr", 3) == 0 || strncmp(m, "str", 3) == 0)
        return 2;
    if (strncmp(m, "ldm", 3) == 0 || strncmp(m, "stm", 3) == 0 || strcmp(m, "push") == 0)
        return 1 + reg_count(ops);
    if (strcmp(m, "pop") == 0)
        return strstr(ops, "pc") ? 2 + reg_count(ops) : 1 + reg_count(ops);   /* 3+N, N without PC */
    if (strcmp(m, "bl") == 0)
        return 3;
    if (strcmp(m, "b") == 0 || strcmp(m, "bx") == 0 || strcmp(m, "blx") == 0)
        return 2;
    if (m[0] == 'b' && strlen(m) == 3)
        for (size_t i = 0; i < sizeof cc / sizeof cc[0]; i++)
            if (strcmp(m + 1, cc[i]) == 0) {
                *conditional = 1;
                return 1;
            }
    if ((strcmp(m, "mov") == 0 || strcmp(m, "add") == 0) && strncmp(ops, "pc", 2) == 0)
        return 2;
    return 1;
}

static void on_cond_branch(unsigned int vcpu_index, void *userdata)
{
    (void)vcpu_index;
    pending_fallthrough = (uint64_t)(uintptr_t)userdata;
    pending_branch = 1;
}

static void on_tb_start(unsigned int vcpu_index, void *userdata)
{
    (void)vcpu_index;
    if (pending_branch) {
        if ((uint64_t)(uintptr_t)userdata != pending_fallthrough)
            taken++;
        pending_branch = 0;
    }
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    size_t n = qemu_plugin_tb_n_insns(tb);
    struct tb_profile *prof = NULL;
    (void)id;
    if (profile_path && n > 0) {
        prof = calloc(1, sizeof *prof);
        if (prof)
            qemu_plugin_register_vcpu_tb_exec_cb(tb, on_tb_exec, QEMU_PLUGIN_CB_NO_REGS, prof);
    }
    if (model_m0plus)
        qemu_plugin_register_vcpu_tb_exec_cb(tb, on_tb_start, QEMU_PLUGIN_CB_NO_REGS,
                                             (void *)(uintptr_t)qemu_plugin_tb_vaddr(tb));
    if (addrs_path && n > 0) {
        struct tb_addrs *t = calloc(1, sizeof *t + n * sizeof t->pc[0]);
        if (t) {
            t->n = n;
            for (size_t i = 0; i < n; i++) t->pc[i] = qemu_plugin_insn_vaddr(qemu_plugin_tb_get_insn(tb, i));
            t->next = tb_addrs_all;
            tb_addrs_all = t;
            qemu_plugin_register_vcpu_tb_exec_cb(tb, on_tb_addrs, QEMU_PLUGIN_CB_NO_REGS, t);
        }
    }
    for (size_t i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t pc = qemu_plugin_insn_vaddr(insn);
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &total, 1);
        if (model_m0plus) {
            char *dis = qemu_plugin_insn_disas(insn);
            int conditional = 0;
            uint64_t cost = dis ? m0plus_cost(dis, &conditional) : 1;
            free(dis);
            qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &cycles, cost);
            if (conditional)
                qemu_plugin_register_vcpu_insn_exec_cb(
                    insn, on_cond_branch, QEMU_PLUGIN_CB_NO_REGS,
                    (void *)(uintptr_t)(pc + qemu_plugin_insn_size(insn)));
        }
        if (prof) {
            uint64_t *c = profile_counter(qemu_plugin_insn_symbol(insn));
            if (prof->runs == 0 || prof->counter[prof->runs - 1] != c) {
                if (prof->runs < TB_RUNS)
                    prof->counter[prof->runs++] = c;
            }
            prof->insns[prof->runs - 1]++;
        }
        for (int m = 0; m < MARK_COUNT; m++)
            if (mark_set[m] && pc == mark_addr[m])
                qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS,
                                                       (void *)(uintptr_t)m);
    }
}

static void on_exit_cb(qemu_plugin_id_t id, void *userdata)
{
    (void)id;
    (void)userdata;
    emit("total", total);
    if (model_m0plus)
        emit("total_cycles", cycles + taken);
    write_profile();
    write_addrs();
    if (out)
        fclose(out);
    out = NULL;
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc,
                                           char **argv)
{
    (void)info;
    for (int i = 0; i < argc; i++) {
        const char *eq = strchr(argv[i], '=');
        int known = 0;
        if (!eq) {
            fprintf(stderr, "insn-count: argument '%s' is not name=value\n", argv[i]);
            return -1;
        }
        if (strncmp(argv[i], "cycles=", 7) == 0) {
            if (strcmp(eq + 1, "m0plus") != 0) {
                fprintf(stderr, "insn-count: only cycles=m0plus is known\n");
                return -1;
            }
            model_m0plus = 1;
            continue;
        }
        if (strncmp(argv[i], "profile=", 8) == 0) {
            profile_path = dup_string(eq + 1);
            continue;
        }
        if (strncmp(argv[i], "addrs=", 6) == 0) {
            addrs_path = dup_string(eq + 1);
            continue;
        }
        if (strncmp(argv[i], "out=", 4) == 0) {
            out = fopen(eq + 1, "w");
            if (!out) {
                perror(eq + 1);
                return -1;
            }
            continue;
        }
        for (int m = 0; m < MARK_COUNT; m++) {
            size_t len = strlen(mark_names[m]);
            if ((size_t)(eq - argv[i]) == len && strncmp(argv[i], mark_names[m], len) == 0) {
                char *end;
                mark_addr[m] = strtoull(eq + 1, &end, 16) & ~(uint64_t)1;
                if (end == eq + 1 || *end != '\0') {
                    fprintf(stderr, "insn-count: bad address in '%s'\n", argv[i]);
                    return -1;
                }
                mark_set[m] = 1;
                known = 1;
            }
        }
        if (!known) {
            fprintf(stderr, "insn-count: unknown argument '%s' (begin, end, pause, resume, out, profile, addrs, cycles)\n",
                    argv[i]);
            return -1;
        }
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_atexit_cb(id, on_exit_cb, NULL);
    return 0;
}
