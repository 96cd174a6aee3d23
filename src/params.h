/* params.h: the parameters of the merging model (doc/model.md).
 *
 * A rwy_params is a plain value: copy it freely.  Every field is in the unit
 * its comment gives; arrival rates are per hour because every interface
 * (options, scenario files, reports) speaks per hour, and the engine converts
 * once.  The table rwy_param_keys[] describes every field for the option
 * parser, the scenario reader, the help text and the report writers, so a new
 * parameter is added in one place.
 */
#ifndef RWY_PARAMS_H
#define RWY_PARAMS_H

#include <stdbool.h>
#include <stddef.h>

#include "error.h"

typedef enum rwy_mode {
    RWY_MODE_VOICE = 0,   /* VHF voice: tau_msg ~ TN(mean, sd; [min, max]) */
    RWY_MODE_DATALINK = 1 /* RPAS/CPDLC datalink: tau_msg = 0 */
} rwy_mode;

/* When a clearance takes effect (beyond the paper; default its model). */
typedef enum rwy_clearance {
    RWY_CLEAR_PAPER = 0,  /* the message time only gates the link check:
                             t_turn = t + eps + eta */
    RWY_CLEAR_MESSAGE,    /* the turn waits for the message: + tau_msg */
    RWY_CLEAR_READBACK    /* and for the pilot's read-back, a second tau_msg */
} rwy_clearance;

/* Wake classes: the paper's table's four (small, large, B757, heavy) by
 * default; ICAO's four (J, H, M, L) and RECAT-EU's six (A to F) as
 * presets; a scenario's own table (key wake, a scenario file's [wake])
 * may name up to six. */
#define RWY_NCLASS 6
#define RWY_CLASS_NAME 16   /* a name's bytes with its terminator */

/* A wake table: n classes, their names ([A-Za-z0-9_-], unique), the
 * arrival separations [nm] by [leader][trailer], 0 where the table has no
 * wake minimum (the minimum radar separation, key mrs, applies), and its
 * reference class: the class of a stream given no fleet beside one that
 * has (-1: none; the fleets must then both be given). */
typedef struct rwy_wake {
    int n;
    int ref;
    char names[RWY_NCLASS][RWY_CLASS_NAME];
    double nm[RWY_NCLASS][RWY_NCLASS];
} rwy_wake;

/* A stream's fleet: classes by name with their shares (summing to 1); n 0
 * for none.  Names, not indices, so a fleet means the same whichever wake
 * table is given with it, and in whatever order; rwy_params_check()
 * refuses a name the table lacks. */
typedef struct rwy_fleet {
    int n;
    char names[RWY_NCLASS][RWY_CLASS_NAME];
    double share[RWY_NCLASS];
} rwy_fleet;

/* Approach airspeeds by class name [kt] (n 0: every class at vref; a
 * class not named flies vref). */
typedef struct rwy_speeds {
    int n;
    char names[RWY_NCLASS][RWY_CLASS_NAME];
    double kt[RWY_NCLASS];
} rwy_speeds;

/* Runway occupancy: one law for every landing (n 0: N(mean, sd^2)
 * truncated to [max(0, mean - 4 sd), mean + 4 sd], mean 0 none), or a law
 * per class named (cmean, csd; a class not named has none). */
typedef struct rwy_rot {
    double mean, sd;
    int n;
    char names[RWY_NCLASS][RWY_CLASS_NAME];
    double cmean[RWY_NCLASS], csd[RWY_NCLASS];
} rwy_rot;

/* How a pair's minimum holds in wind (beyond the paper; pairs.h). */
typedef enum rwy_sepmode {
    RWY_SEP_DISTANCE = 0, /* the minima are distances, flown at ground speed */
    RWY_SEP_TIME          /* each pair keeps its zero-wind time */
} rwy_sepmode;

typedef struct rwy_params {
    double horizon;     /* T [s]; INFINITY = open horizon (live view only) */
    double dt;          /* evaluation step [s] */
    double tsep;        /* minimum separation between slots [s] */
    double tbase;       /* 180 degree turn duration [s] */
    double lambda_si;   /* rate of the exponential part, straight-in [1/h] */
    double lambda_dw;   /* rate of the exponential part, downwind [1/h] */
    double pa;          /* link availability P_A in (0, 1] */
    double mu_on;       /* rate at which a down link comes back [1/s] */
    rwy_mode mode;
    double latency;     /* one-way latency eps, constant [s] */
    double pilot_mean;  /* mean pilot response eta [s]; 0 = none */
    double pilot_shape; /* Gamma shape of eta */
    double tau_mean;    /* voice message time: normal mean [s] */
    double tau_sd;      /* ... standard deviation [s]; 0 = constant tau_mean */
    double tau_min;     /* ... truncation bounds [s] */
    double tau_max;
    /* a mixed fleet (none: one class, every pair T_sep apart): each
     * aircraft's wake class drawn independently with these shares, pairs
     * apart as pairs.h says */
    rwy_fleet fleet_si, fleet_dw;
    rwy_wake wake;      /* the paper's table 1 by default */
    double vref;        /* approach speed converting T_mu [kt] */
    rwy_rot rot;        /* runway occupancy; none by default */
    rwy_clearance clearance;
    double warmup;      /* steady state: metrics over (warmup, T] [s]; 0 none */
    bool drain;         /* steady state: after T no downwind entry, the
                           straight-in stream goes on until every downwind
                           aircraft that entered has merged (set by run's
                           --drain; not a scenario key) */
    bool ideal;         /* set by rwy_params_make_ideal(); provenance only */
    /* separation physics (pairs.h; the defaults change nothing) */
    double mrs;         /* minimum radar separation [nm], where a table has
                           no wake minimum */
    rwy_speeds vapp;    /* approach airspeeds by class; none: vref */
    double approach_path; /* common approach path gamma [nm] */
    double headwind;    /* on the common path [kt] (negative: a tailwind) */
    rwy_sepmode separation;
} rwy_params;

/* The paper's table 1: small, large, b757, heavy (reference large);
 * ICAO Doc 4444's J, H, M, L (reference M); RECAT-EU's A to F (reference
 * D, upper medium).  Sources in doc/model.md. */
extern const rwy_wake rwy_wake_paper, rwy_wake_icao, rwy_wake_recat_eu;

/* Whether a stream's fleet is set. */
bool rwy_params_has_fleet(const rwy_fleet *f);
/* Whether either stream has one (the wake table then applies). */
bool rwy_params_any_fleet(const rwy_params *p);
/* Whether pairs are apart by anything but T_sep: a fleet or occupancy
 * (the paper's model otherwise, its closed forms and outputs as they were). */
bool rwy_params_pairs(const rwy_params *p);
/* The index of the class called name in w, or -1. */
int rwy_wake_find(const rwy_wake *w, const char *name);
/* w's class names, ", " apart, into buf (for messages and reports). */
void rwy_wake_names(const rwy_wake *w, char *buf, size_t n);
/* The share of the class called name in f (0 when absent). */
double rwy_fleet_share(const rwy_fleet *f, const char *name);
/* Whether any key beyond the paper's one-class model is set: a fleet,
 * occupancy, or a key of the separation physics away from its default
 * (reports then say who lands how far apart, per stream and class). */
bool rwy_params_extended(const rwy_params *p);

/* The model's defaults (doc/model.md, "Parameters and defaults"). */
void rwy_params_default(rwy_params *p);

/* The appendix's setting: P_A = 1, no latency, no pilot delay, no message
 * time (datalink).  Leaves traffic and geometry as they are. */
void rwy_params_make_ideal(rwy_params *p);

/* Effective rate beta = 1 / (T_sep + 1/Lambda), both per hour. */
double rwy_beta_from_lambda(double lambda_per_h, double tsep);
/* Inverse of the above; NAN unless 0 < beta < 3600 / tsep. */
double rwy_lambda_from_beta(double beta_per_h, double tsep);

/* What one replication may cost, beyond which a parameter set is refused
 * (rwy_params_check), so that no value in range makes a run hang or
 * exhaust memory: expected aircraft (straight-in slots up to T + T_base +
 * 2 T_sep and downwind entries up to T), evaluations of a holding aircraft
 * (one every dt: T / dt, and 3600 / dt in any hour, the open horizon of
 * the live view included), and link periods (2 mu_on (1 - P_A) a second). */
#define RWY_MAX_AIRCRAFT 2e6
#define RWY_MAX_EVALS 2e9
#define RWY_MAX_EVALS_PER_HOUR 1e8
#define RWY_MAX_LINK_PERIODS 1e7
/* dt at most T_sep / RWY_DT_PER_TSEP: evaluations dt apart step over open
 * windows narrower than dt, and the schedule's windows are T_sep wide. */
#define RWY_DT_PER_TSEP 10
/* The least ground speed a class may fly its final at [kt]: below it a
 * pair's time is no approach's (and unbounded as it goes to 0). */
#define RWY_MIN_GROUND_SPEED 10.0

/* Aircraft one replication holds, expected: straight-in slots over T +
 * T_base + 2 T_sep and downwind entries over T, at their effective rates. */
double rwy_params_expected_aircraft(const rwy_params *p);

/* Checks the whole set, including relations between fields and the work
 * bounds above.  Returns 0, or
 * RWY_EINVAL with a one-line message in err that starts with the offending
 * key's name and a colon and says what is allowed.  bad, when not NULL, gets the
 * index in rwy_param_keys of the key to blame and, for a relation between
 * two keys, of the other one (else -1). */
int rwy_params_check(const rwy_params *p, char *err, size_t errlen, int bad[2]);
/* The same but the work bounds (dt against the pairs, the horizon, the
 * link): what the closed forms need, which simulate nothing. */
int rwy_params_check_forms(const rwy_params *p, char *err, size_t errlen, int bad[2]);

/* ---- the key table ---------------------------------------------------- */

typedef enum rwy_key_kind {
    RWY_KEY_REAL,  /* a double field with a range */
    RWY_KEY_MODE,  /* the rwy_mode field */
    RWY_KEY_FLEET, /* rwy_fleet: "large=0.5,heavy=0.5" or "none" */
    RWY_KEY_WAKE,  /* rwy_wake: "paper", or NAME=nm,nm,...;NAME=... a row a
                      leader, its trailers in the rows' order */
    RWY_KEY_ROT,   /* rwy_rot: "MEAN,SD" each in the key's range, or
                      CLASS=MEAN:SD,... a law per class */
    RWY_KEY_SPEEDS,/* rwy_speeds: CLASS=KT,... in the key's range, or "none" */
    RWY_KEY_ENUM   /* an int-sized enum field, one of the key's words */
} rwy_key_kind;

/* The bytes of a key's field. */
size_t rwy_param_key_size(int key);

typedef struct rwy_param_key {
    const char *name;   /* option and scenario key: "lambda-si" (a scenario
                           file may also write lambda_si) */
    rwy_key_kind kind;
    size_t offset;      /* of the field in rwy_params */
    double lo, hi;      /* allowed range */
    bool lo_open, hi_open;
    const char *unit;   /* "s", "/h", "/s" or "" */
    const char *symbol; /* the model's symbol, for help and reports */
    const char *help;
    const char *const *words;  /* RWY_KEY_ENUM: NULL-terminated, in enum order */
    bool extension;     /* beyond the first release: listings that must stay
                           as they were (a sweep's header, a CSV report's
                           columns) give it only when not at its default */
} rwy_param_key;

extern const rwy_param_key rwy_param_keys[];
extern const size_t rwy_n_param_keys;

/* Index of a key by name ('-' and '_' are the same), or -1. */
int rwy_param_key_find(const char *name);

/* Sets one field from text.  Returns 0, or RWY_EINVAL with "VALUE is ...;
 * allowed ..." in err (the caller adds which option or file line it came
 * from). */
int rwy_param_key_set(rwy_params *p, int key, const char *text, char *err,
                      size_t errlen);

/* Room for the longest text a key formats to (a six-class wake table),
 * with its terminator. */
#define RWY_KEY_TEXT 1024

/* Formats the field's value (shortest text that reads back exactly). */
void rwy_param_key_format(const rwy_params *p, int key, char *buf, size_t n);

/* Whether key's field in p formats as the default's does. */
bool rwy_param_key_is_default(const rwy_params *p, int key);
/* Whether a listing that keeps to the first release's keys gives it: not an
 * extension, or one set away from its default. */
bool rwy_param_key_listed(const rwy_params *p, int key);

/* "(0, 1]", "[0, inf)", "voice|datalink" */
void rwy_param_key_range(int key, char *buf, size_t n);

/* Parses a finite double in plain decimal notation, [+-]D[.D][e[+-]D],
 * that fills the whole string (no blanks, hexadecimal, "inf" or "nan"); an
 * underflow gives its tiny value.  0, or RWY_EINVAL when the text is not
 * one. */
int rwy_parse_double(const char *text, double *out);

/* Shortest %g form of x that strtod reads back as x ("inf", "nan" too). */
void rwy_format_double(double x, char *buf, size_t n);

const char *rwy_mode_name(rwy_mode m);

#endif
