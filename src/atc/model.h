/* model.h: the learned cost the planner pays, J = J_route + J_space.
 *
 * J_route: one weight per cell of a coarse grid over (x, y, z, psi) at
 * 0.25 km, 0.25 km, 0.125 km and 2 pi / 50 rad (about 0.125 rad), looked
 * up at the nearest cell; a sparse map, and `unseen` (100) for cells it
 * does not hold, so that the planner stays where traffic flies.
 * J_space: for each other aircraft present at the same time,
 * u max(L_xy - d_xy, 0) max(L_z - |dz|, 0), thresholds learned.
 *
 * The model file is a CSV with a versioned preamble:
 *     # rwycap atc model 1
 *     # grid 0.25 0.25 0.125 50
 *     # unseen 100
 *     # spacing 7.5 3 1            (L_xy [km], L_z [km], u)
 *     # trained ...                (free text: what it learned from)
 *     ix,iy,iz,ipsi,weight
 * and one row per cell held.  Another grid or version is refused.
 *
 * Two caches give the same J bit for bit, only faster (the planner asks
 * for J some 90 times an expansion): atc_route_index, the map laid out
 * for locality, and atc_space_memo, the others' positions at each time
 * sampled.
 *
 * Ownership: atc_model owns its map; atc_model_free() releases it.  The
 * lookups only read, so threads may plan against one model at once.  An
 * atc_route_index owns its arrays and is a copy: it stays valid after the
 * model changes or goes, but then no longer agrees with it.  An
 * atc_space_memo belongs to one thread and one list of others.
 */
#ifndef ATC_MODEL_H
#define ATC_MODEL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "lattice.h"
#include "track.h"

#define ATC_MODEL_VERSION 1
#define ATC_GRID_XY 0.25
#define ATC_GRID_Z 0.125
#define ATC_GRID_PSI_BINS 50

typedef struct atc_model {
    uint64_t *key;        /* packed cell + 1; 0 marks an empty slot */
    double *w;
    size_t n, cap;
    double unseen;
    double l_xy, l_z, u;
    char trained[400];
} atc_model;

/* An empty model: unseen 100, L_xy 7.5 km, L_z 3 km, u 1. */
void atc_model_init(atc_model *m);
void atc_model_free(atc_model *m);

/* The grid cell of a state, packed; false when outside the grid's range
 * (+-8000 km, -64 to 64 km high). */
bool atc_model_cell(double x, double y, double z, double psi, uint64_t *cell);

/* The weight of a cell (unseen when not held). */
double atc_model_weight(const atc_model *m, uint64_t cell);
/* Sets a cell's weight; 0 or RWY_ENOMEM. */
int atc_model_set(atc_model *m, uint64_t cell, double w);

double atc_model_route(const atc_model *m, double x, double y, double z, double psi);

/* J_space at (x, y, z, t) against the tracks others[0..n) (those present
 * at t), and its derivatives by L_xy and L_z in grad (may be NULL). */
double atc_model_space(const atc_model *m, const atc_track *const *others, size_t n,
                       double x, double y, double z, double t, double grad[2]);

/* The route map per (ix, iy) column of its bounding box: a dense block
 * over the column's heights and (circular) run of headings, each entry
 * an index into the map's distinct weights.  The hash scatters a
 * primitive's neighbouring cells over megabytes; here they are bytes
 * apart. */
typedef struct atc_route_col {
    uint32_t off;          /* first entry in idx */
    int16_t iz0;
    uint16_t nz;           /* 0: no cell held in this column */
    uint8_t ipsi0, npsi;   /* headings ipsi0, ipsi0 + 1, ... (mod the bins) */
} atc_route_col;

typedef struct atc_route_index {
    long ix0, iy0;
    size_t nx, ny;
    atc_route_col *col;    /* nx * ny, row-major in y */
    uint16_t *idx;         /* into w */
    double *w;             /* the distinct weights, unseen among them */
    uint16_t unseen_idx;   /* unseen's entry in w */
    double unseen;
} atc_route_index;

/* 0; RWY_ENOMEM; or RWY_EFAIL when the map does not fit the layout (more
 * than 65535 distinct weights, or a box too large to hold densely): then
 * use the model itself.  *r is empty unless 0. */
int atc_route_index_build(atc_route_index *r, const atc_model *m);
void atc_route_index_free(atc_route_index *r);
/* atc_model_route() of the model it was built from, the same bits. */
double atc_route_index_at(const atc_route_index *r, double x, double y, double z, double psi);

/* The palette index (into r->w) of the weight atc_route_index_at gives. */
uint16_t atc_route_index_idx(const atc_route_index *r, double x, double y, double z,
                             double psi);

/* J_route at every cost sample of the primitives from a lattice cell
 * (plan.h samples them at the same offsets from any cell's centre), kept
 * per cell: a case study expands each cell it meets some ten times
 * (by its flights, passes and depths), and J_route does not depend on
 * time.  Direct-mapped (a cell replaces the one in its slot), as palette
 * indices of the route index it was made for: 188 bytes a cell.
 * Ownership: the memo owns its arrays; the index and lattice are the
 * caller's and must outlive it (and the index must not change). */
#define ATC_ROUTE_MEMO_SAMPLES (ATC_NPRIM * ATC_COST_SAMPLES)
typedef struct atc_route_memo {
    const atc_route_index *r;
    const atc_lattice *L;
    uint64_t *key;         /* packed cell + 1, 0 empty */
    uint16_t (*idx)[ATC_ROUTE_MEMO_SAMPLES];
    size_t cap;            /* a power of two */
} atc_route_memo;

/* For cap cells (rounded up to a power of two).  0 or RWY_ENOMEM (*m
 * then empty). */
int atc_route_memo_init(atc_route_memo *m, const atc_route_index *r, const atc_lattice *L,
                        size_t cap);
void atc_route_memo_free(atc_route_memo *m);
/* r[k][i]: J_route at sample i of primitive k from c, the same bits as
 * atc_route_index_at at that sample's point. */
void atc_route_memo_fill(atc_route_memo *m, atc_cell c,
                         double r[ATC_NPRIM][ATC_COST_SAMPLES]);

/* The positions of others[0..n) present at each time J_space was asked
 * at, in the others' order, kept per exact time: a search samples only
 * a few hundred distinct times (its start plus 5 s steps) but millions of
 * points.  Valid for one list of others: reset it when that changes. */
typedef struct atc_space_slot {
    double t;
    uint32_t off, n;       /* positions pos[3 off ..), n of them */
    bool used;
} atc_space_slot;

/* The focus: the others at a time that can come within L of any point
 * near a centre (an expansion's primitives stay within the lattice's
 * rates of their start), so each sample there visits only those. */
#define ATC_SPACE_NEAR_TIMES 8
typedef struct atc_space_near {
    double t;
    uint32_t off, n;       /* positions near[3 off ..), n of them */
} atc_space_near;

typedef struct atc_space_memo {
    atc_space_slot *slot;
    size_t cap, used;      /* cap a power of two (or 0) */
    unsigned shift;        /* 64 - log2(cap) */
    double *pos;           /* x, y, z of each */
    size_t npos, pcap;     /* in doubles */
    bool focused;
    double cx, cy, cz, rxy, rz;
    atc_space_near near_t[ATC_SPACE_NEAR_TIMES];
    size_t n_near_t;
    double *near;
    size_t nnear, ncap;    /* in doubles */
} atc_space_memo;

void atc_space_memo_init(atc_space_memo *s);
/* Forgets every time, keeping the memory. */
void atc_space_memo_reset(atc_space_memo *s);
void atc_space_memo_free(atc_space_memo *s);
/* The points asked from now until the next focus lie within rxy of
 * (x, y) along each axis and within rz of z (others are asked of in full,
 * so a wrong promise costs time, not bits). */
void atc_space_memo_focus(atc_space_memo *s, double x, double y, double z, double rxy,
                          double rz);

/* atc_model_space() without its gradient, the same bits, the positions
 * from the memo (filled on a miss; when memory runs out, computed as
 * atc_model_space() does, so the result never depends on it). */
double atc_model_space_memo(const atc_model *m, atc_space_memo *s,
                            const atc_track *const *others, size_t n, double x, double y,
                            double z, double t);

/* What a search asked of J_space, so that its plan can stand for a later
 * search (fleet.h, ATC_CACHE_PLANS): whether every J_space it got was 0,
 * and for each cost sample time after its start t0 (k = 1, 2, ... at
 * about t0 + k step) the box its sample points filled.  A search making
 * the same queries against others none of whom comes within L_xy of a
 * box (along x or y) or L_z of it (in height) at that time gets J_space 0
 * at every one of them, so it makes the same queries: the same plan.
 * Owned by its user; atc_space_rec_free() releases it. */
typedef struct atc_space_box {
    double lo[3], hi[3];   /* x, y, z; lo > hi: no sample */
} atc_space_box;

typedef struct atc_space_rec {
    double t0, step;
    bool touched;          /* a J_space was not 0 (or memory ran out):
                              stands for nothing */
    atc_space_box *box;    /* box[k - 1] */
    size_t n, cap;
} atc_space_rec;

/* Empties it for a search from t0 sampled every step seconds. */
void atc_space_rec_start(atc_space_rec *r, double t0, double step);
void atc_space_rec_free(atc_space_rec *r);
/* Notes J_space s at a sample point. */
void atc_space_rec_add(atc_space_rec *r, double x, double y, double z, double t, double s);
/* Whether an other at (x, y, z) leaves J_space 0 at every point of box
 * b, as both atc_model_space() and the memo compute it (with a margin
 * far above their rounding). */
bool atc_space_box_clear(const atc_model *m, const atc_space_box *b, double x, double y,
                         double z);

/* The planner's cost (atc_cost.j) with this context; and the guide from
 * a field of the model (atc_cost.guide, field.h), NAN without one. */
struct atc_field;
typedef struct atc_cost_ctx {
    const atc_model *m;
    const atc_track *const *others;
    size_t n_others;
    const struct atc_field *field;
    const atc_route_index *route;   /* m's, or NULL: m's hash */
    atc_space_memo *space;          /* for these others, or NULL: none */
    atc_space_rec *rec;             /* what the search asks, or NULL */
    atc_route_memo *route_memo;     /* of route, or NULL */
} atc_cost_ctx;
double atc_model_cost(void *ctx, double x, double y, double z, double psi, double t);
/* The two parts of atc_model_cost for atc_cost's split form: J_space
 * (noted in rec as atc_model_cost notes it), and J_route at a cell's
 * samples from the route memo (false without one). */
double atc_model_space_at(void *ctx, double x, double y, double z, double t);
bool atc_model_route_at(void *ctx, atc_cell c, double r[ATC_NPRIM][ATC_COST_SAMPLES]);
/* atc_cost.focus: focuses the context's space memo (if any). */
void atc_model_focus(void *ctx, double x, double y, double z, double rxy, double rz);
double atc_model_guide(void *ctx, double x, double y);

/* A 64-bit digest of what the model is (every cell's key and weight, in
 * any order, and unseen and the spacing), for a file of its results to
 * name it by: a model retrained in place has another. */
uint64_t atc_model_digest(const atc_model *m);

/* Cells in key order; 0, RWY_ENOMEM, or RWY_EIO on a stream error. */
int atc_model_write(FILE *f, const atc_model *m);
/* 0, or RWY_EINPUT (missing, unreadable, not a model of this version and
 * grid, a bad row) or RWY_ENOMEM, with "PATH:LINE: what" in err (*m then
 * empty). */
int atc_model_read(const char *path, atc_model *m, char *err, size_t errlen);

#endif
