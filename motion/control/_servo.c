/* The control core's servo tick, compiled: runs blocks of 1 kHz ticks in C.
 *
 * Why C: the tick is ~40 small numpy operations on 12-element arrays; each costs ~0.25 us of
 * call overhead, so the Python tick is ~2x the cost of the MuJoCo step it drives. Numba's call
 * overhead is no better at this size. This kernel does exactly the arithmetic of
 * MotionController.tick (motion/control/api.py), per tick, in the same order:
 *
 *   pos_prev = pos; pos = enc - offset
 *   every moving group: X[QREF:AREF+1, cols] = buf[k]; k += 1
 *   e_prev = e; e = q_ref - pos; I = clip(I + e, i_lo, i_hi)
 *   u = clip(sum_rows(X * G), u_lo, u_hi)
 *   |e| -> abs_e, max_abs_e, within = |e| <= fe_eff
 *   trace row (when enabled and due); plant step (the plant's own native step function)
 *
 * It only runs the *plain* ticks: every busy group follows a buffered reference that has rows
 * left, no limit switch is active or latched, no drive is cut. A tick that needs the
 * controller's Python reactions (a following-error trip: within false) is undone and the block
 * ends there, so the Python tick runs it and handles the event; anything else (settling at the
 * end of a buffer, homing, stops, jogs) the caller runs in Python. The plant step is a C
 * function pointer from the plant (motion/control/plant.py, "native step"), so the core still
 * knows nothing about the simulator.
 *
 * Frames and units are those of the controller: joint positions [rad | m], commands in the
 * drives' units (speed references), period [s].
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#define MAXN 64
#define MAXG 8

typedef int (*plant_step_fn)(void *ctx);

typedef struct {
    Py_ssize_t N;
    double *X, *G;                  /* (6, N): E, E_PREV, I, Q_REF, QD_REF, QDD_REF / gains */
    double *pos, *pos_prev, *offset;
    const double *enc;              /* the plant's encoder buffer (N,) */
    const uint8_t *sw;              /* the plant's switch buffer (N, 2) bool */
    const double *i_lo, *i_hi, *u_lo, *u_hi;
    double *u, *abs_e, *max_abs_e;
    const double *fe_eff;
    uint8_t *within;
    plant_step_fn step;
    void *plant_ctx;
    double period;
    /* trace (enabled when tr_t != NULL) */
    Py_ssize_t tr_decimate, tr_cap;
    int tr_stop_when_full;          /* end the block on the tick that fills the trace */
    /* the monitor's switch bookkeeping (Monitor.new_switches), bound by bind_switches */
    const uint8_t *sw_homing;       /* (N, 2) switches a homing search expects */
    uint8_t *sw_latched;            /* (N, 2) handled switches, ignored until released */
    int64_t *sw_release;            /* (N, 2) ticks inactive since latched */
    const double *latch_pos;        /* (N, 2) where each was latched */
    const double *release_dist;     /* (N,) how far back inside re-arms a latched switch */
    int64_t release_ticks;
    double *tr_t, *tr_q, *tr_qd, *tr_qref, *tr_qdref, *tr_e, *tr_u;
} servo_ctx;

static void *as_ptr(PyObject *o) {
    if (o == Py_None) return NULL;
    return PyLong_AsVoidPtr(o);
}

static void ctx_free(PyObject *cap) {
    void *p = PyCapsule_GetPointer(cap, "wallbuilder.servo_ctx");
    PyMem_Free(p);
}

/* bind(N, X, G, pos, pos_prev, offset, enc, sw, i_lo, i_hi, u_lo, u_hi, u, abs_e, max_abs_e,
 *      fe_eff, within, step_fn, plant_ctx, period, tr_decimate, tr_cap, tr_stop_when_full, tr_t, tr_q, tr_qd,
 *      tr_qref, tr_qdref, tr_e, tr_u) -> capsule.  Every array argument is an address (int)
 * of a C-contiguous buffer the caller keeps alive; trace addresses may be None. */
static PyObject *bind(PyObject *self, PyObject *args) {
    Py_ssize_t N, dec, cap;
    int stop_full;
    double period;
    PyObject *o[27];
    if (!PyArg_ParseTuple(args, "nOOOOOOOOOOOOOOOOOOdnnpOOOOOOO", &N,
                          &o[0], &o[1], &o[2], &o[3], &o[4], &o[5], &o[6], &o[7], &o[8], &o[9],
                          &o[10], &o[11], &o[12], &o[13], &o[14], &o[15], &o[16], &o[17],
                          &period, &dec, &cap, &stop_full,
                          &o[18], &o[19], &o[20], &o[21], &o[22], &o[23], &o[24]))
        return NULL;
    if (N <= 0 || N > MAXN) {
        PyErr_Format(PyExc_ValueError, "servo kernel: N = %zd axes (1..%d)", N, MAXN);
        return NULL;
    }
    servo_ctx *c = PyMem_Calloc(1, sizeof(servo_ctx));
    if (!c) return PyErr_NoMemory();
    c->N = N;
    c->X = as_ptr(o[0]); c->G = as_ptr(o[1]);
    c->pos = as_ptr(o[2]); c->pos_prev = as_ptr(o[3]); c->offset = as_ptr(o[4]);
    c->enc = as_ptr(o[5]); c->sw = as_ptr(o[6]);
    c->i_lo = as_ptr(o[7]); c->i_hi = as_ptr(o[8]); c->u_lo = as_ptr(o[9]); c->u_hi = as_ptr(o[10]);
    c->u = as_ptr(o[11]); c->abs_e = as_ptr(o[12]); c->max_abs_e = as_ptr(o[13]);
    c->fe_eff = as_ptr(o[14]); c->within = as_ptr(o[15]);
    c->step = (plant_step_fn)as_ptr(o[16]); c->plant_ctx = as_ptr(o[17]);
    c->period = period;
    c->tr_decimate = dec > 0 ? dec : 1; c->tr_cap = cap; c->tr_stop_when_full = stop_full;
    c->tr_t = as_ptr(o[18]); c->tr_q = as_ptr(o[19]); c->tr_qd = as_ptr(o[20]);
    c->tr_qref = as_ptr(o[21]); c->tr_qdref = as_ptr(o[22]); c->tr_e = as_ptr(o[23]); c->tr_u = as_ptr(o[24]);
    if (PyErr_Occurred()) { PyMem_Free(c); return NULL; }
    if (!c->X || !c->G || !c->pos || !c->pos_prev || !c->offset || !c->enc || !c->sw || !c->i_lo ||
        !c->i_hi || !c->u_lo || !c->u_hi || !c->u || !c->abs_e || !c->max_abs_e || !c->fe_eff ||
        !c->within || !c->step) {
        PyMem_Free(c);
        PyErr_SetString(PyExc_ValueError, "servo kernel: a required buffer address is null");
        return NULL;
    }
    PyObject *capsule = PyCapsule_New(c, "wallbuilder.servo_ctx", ctx_free);
    if (!capsule) PyMem_Free(c);
    return capsule;
}

/* bind_switches(ctx, sw_homing, sw_latched, sw_release, latch_pos, release_distance,
 *                release_ticks): the monitor's arrays (addresses), see Monitor.new_switches. */
static PyObject *bind_switches(PyObject *self, PyObject *args) {
    PyObject *cap, *o[5];
    long long ticks;
    if (!PyArg_ParseTuple(args, "OOOOOOL", &cap, &o[0], &o[1], &o[2], &o[3], &o[4], &ticks)) return NULL;
    servo_ctx *c = PyCapsule_GetPointer(cap, "wallbuilder.servo_ctx");
    if (!c) return NULL;
    void *p[5];
    for (int j = 0; j < 5; ++j) {
        p[j] = as_ptr(o[j]);
        if (PyErr_Occurred()) return NULL;
        if (!p[j]) {
            PyErr_SetString(PyExc_ValueError, "servo kernel: a switch buffer address is null");
            return NULL;
        }
    }
    c->sw_homing = p[0]; c->sw_latched = p[1]; c->sw_release = p[2]; c->latch_pos = p[3];
    c->release_dist = p[4]; c->release_ticks = ticks;
    Py_RETURN_NONE;
}

/* A pressed switch that neither a homing search expects nor is latched: a hard-limit event
 * (Python). A pressed switch cannot be released in the same tick (release needs it inactive),
 * so this holds before and after the tick's release bookkeeping. */
static int unexpected_switch(const servo_ctx *c) {
    for (Py_ssize_t j = 0; j < 2 * c->N; ++j)
        if (c->sw[j] && !c->sw_homing[j] && !c->sw_latched[j]) return 1;
    return 0;
}

/* Monitor.new_switches' release of latched switches, element for element; returns whether any
 * switch is still latched. */
static int release_switches(servo_ctx *c) {
    const Py_ssize_t N = c->N;
    int any = 0;
    for (Py_ssize_t i = 0; i < N; ++i) {
        for (int side = 0; side < 2; ++side) {
            Py_ssize_t j = 2 * i + side;
            if (c->sw_latched[j] && !c->sw[j]) c->sw_release[j] += 1;
            if (c->sw[j]) c->sw_release[j] = 0;
            double thr = side == 0 ? c->latch_pos[j] + c->release_dist[i] : c->latch_pos[j] - c->release_dist[i];
            int inside = side == 0 ? c->pos[i] > thr : c->pos[i] < thr;
            if (c->sw_release[j] >= c->release_ticks && inside && c->sw_latched[j]) {
                c->sw_latched[j] = 0;
                c->sw_release[j] = 0;
            }
            any |= c->sw_latched[j];
        }
    }
    return any;
}

static double clip(double x, double lo, double hi) {
    /* numpy's clip: minimum(maximum(x, lo), hi) */
    x = x < lo ? lo : x;
    return x > hi ? hi : x;
}

/* One busy group's reference generator, as the int64 record of the caller's group table
 * (REC fields; addresses of the caller's arrays):
 *   type 0, a buffered reference (moves, trajectories, contours, gearing, homing back-off):
 *     [0, buf (K, 3, nc), K, k (in/out), col0, nc, -, -, -, -]
 *   type 1, the velocity reference of a breakpoint (homing) search, AxisGroup._home_step:
 *     [1, q, v, v_target, col0, nc, acc, origin, max_travel, searching (uint8), switch (intp:
 *      each axis' searched switch as a flat index into the (N, 2) switches)]
 * A type-1 tick integrates the speed toward its target at +-acc (the same arithmetic as
 * AxisGroup._velocity_integrate); the block ends before a tick where Python decides: a switch
 * (the search's trip, caught by the switch check), an axis past its search travel, or the
 * search over and at rest (that tick is undone). */
#define REC 11
#define MAXNC 16

static int vel_far(const int64_t *r) {
    const double *q = (const double *)(intptr_t)r[1], *org = (const double *)(intptr_t)r[7];
    const double *trav = (const double *)(intptr_t)r[8];
    const uint8_t *srch = (const uint8_t *)(intptr_t)r[9];
    for (int64_t j = 0; j < r[5]; ++j)
        if (srch[j] && fabs(q[j] - org[j]) > trav[j]) return 1;
    return 0;
}

static int vel_hit(const int64_t *r, const uint8_t *sw) {
    const uint8_t *srch = (const uint8_t *)(intptr_t)r[9];
    const int64_t *flat = (const int64_t *)(intptr_t)r[10];
    for (int64_t j = 0; j < r[5]; ++j)
        if (srch[j] && sw[flat[j]]) return 1;
    return 0;
}

static int vel_finished(const int64_t *r) {
    const double *v = (const double *)(intptr_t)r[2];
    const uint8_t *srch = (const uint8_t *)(intptr_t)r[9];
    for (int64_t j = 0; j < r[5]; ++j)
        if (srch[j] || v[j] != 0.0) return 0;
    return 1;
}

static void vel_step(const int64_t *r, double *X, Py_ssize_t N, double dt) {
    double *q = (double *)(intptr_t)r[1], *v = (double *)(intptr_t)r[2];
    const double *vt = (const double *)(intptr_t)r[3], *acc = (const double *)(intptr_t)r[6];
    const int64_t col0 = r[4], nc = r[5];
    double *rq = X + 3 * N + col0, *rv = X + 4 * N + col0, *ra = X + 5 * N + col0;
    const double idt = 1.0 / dt;
    if (memcmp(v, vt, nc * sizeof(double)) == 0) {  /* cruising or at rest: q += v dt */
        for (int64_t j = 0; j < nc; ++j) {
            q[j] = q[j] + v[j] * dt;
            rq[j] = q[j]; rv[j] = v[j]; ra[j] = 0.0;
        }
        return;
    }
    for (int64_t j = 0; j < nc; ++j) {
        double lim = acc[j] * dt;
        double dv = clip(vt[j] - v[j], -lim, lim);
        double tmp = (dv * 0.5 + v[j]) * dt;      /* q += (v_old + v_new) / 2 * dt */
        q[j] = q[j] + tmp;
        v[j] = v[j] + dv;
        rq[j] = q[j]; rv[j] = v[j]; ra[j] = dv * idt;
    }
}

/* run(ctx, groups, ngroups, n, tick0, t0, trace_count) -> (ticks_run, trace_count, stop)
 *
 * groups: address of an int64 table of ngroups records (see REC above), updated in place.
 * tick0: the controller's tick count (trace decimation); t0: plant time [s] at the first
 * tick. stop: 0 = n ticks ran, 1 = a switch needs Python (unexpected: a hard limit; or the one a
 * homing search looks for), 2 = a buffer ended, 3 = a following-error
 * trip (that tick was undone), 4 = the plant step refused, 5 = this tick filled the trace (a
 * thinning trace: the caller halves it and carries on), 6 = a homing search needs Python (past
 * its travel, or over and at rest). */
static PyObject *run(PyObject *self, PyObject *args) {
    PyObject *cap;
    void *gaddr_o;
    PyObject *gobj;
    Py_ssize_t ng, n, tick0, tcount;
    double t0;
    if (!PyArg_ParseTuple(args, "OOnnndn", &cap, &gobj, &ng, &n, &tick0, &t0, &tcount))
        return NULL;
    servo_ctx *c = PyCapsule_GetPointer(cap, "wallbuilder.servo_ctx");
    if (!c) return NULL;
    gaddr_o = PyLong_AsVoidPtr(gobj);
    if (PyErr_Occurred()) return NULL;
    if (ng < 0 || ng > MAXG || (ng > 0 && !gaddr_o)) {
        PyErr_SetString(PyExc_ValueError, "servo kernel: bad group table");
        return NULL;
    }
    int64_t *gr = (int64_t *)gaddr_o;
    for (Py_ssize_t g = 0; g < ng; ++g) {
        const int64_t *r = gr + REC * g;
        if ((r[0] != 0 && r[0] != 1) || r[4] < 0 || r[5] <= 0 || r[5] > MAXNC || r[4] + r[5] > c->N) {
            PyErr_SetString(PyExc_ValueError, "servo kernel: bad group record");
            return NULL;
        }
    }
    const Py_ssize_t N = c->N;
    double *X = c->X, *G = c->G;
    double *e = X, *e_prev = X + N, *ii = X + 2 * N, *qref = X + 3 * N;
    double save_pos[MAXN], save_prev[MAXN], save_e[MAXN], save_ep[MAXN], save_i[MAXN], save_m[MAXN];
    double save_ref[3 * MAXN];
    double save_vq[MAXG][MAXNC], save_vv[MAXG][MAXNC];
    if (!c->sw_latched) {
        PyErr_SetString(PyExc_ValueError, "servo kernel: switches not bound (bind_switches)");
        return NULL;
    }
    int any_latched = 0;
    for (Py_ssize_t j = 0; j < 2 * N; ++j) any_latched |= c->sw_latched[j];
    Py_ssize_t done = 0;
    int stop = 0;
    for (; done < n; ++done) {
        /* plain tick only: no unexpected switch, no homing search's switch found */
        if (unexpected_switch(c)) { stop = 1; break; }
        for (Py_ssize_t g = 0; g < ng; ++g) {
            const int64_t *r = gr + REC * g;
            if (r[0] == 0 && r[3] >= r[2]) { stop = 2; break; }
            if (r[0] == 1 && vel_hit(r, c->sw)) { stop = 1; break; }
            if (r[0] == 1 && vel_far(r)) { stop = 6; break; }
        }
        if (stop) break;
        memcpy(save_pos, c->pos, N * sizeof(double));
        memcpy(save_prev, c->pos_prev, N * sizeof(double));
        memcpy(save_e, e, N * sizeof(double));
        memcpy(save_ep, e_prev, N * sizeof(double));
        memcpy(save_i, ii, N * sizeof(double));
        memcpy(save_m, c->max_abs_e, N * sizeof(double));
        for (Py_ssize_t r = 0; r < 3; ++r)
            memcpy(save_ref + r * N, X + (3 + r) * N, N * sizeof(double));
        for (Py_ssize_t g = 0; g < ng; ++g) {
            const int64_t *r = gr + REC * g;
            if (r[0] == 1) {
                memcpy(save_vq[g], (const double *)(intptr_t)r[1], r[5] * sizeof(double));
                memcpy(save_vv[g], (const double *)(intptr_t)r[2], r[5] * sizeof(double));
            }
        }

        for (Py_ssize_t j = 0; j < N; ++j) {
            c->pos_prev[j] = c->pos[j];
            c->pos[j] = c->enc[j] - c->offset[j];
        }
        int python_next = 0;   /* a homing search ended at rest: Python finishes it this tick */
        for (Py_ssize_t g = 0; g < ng; ++g) {
            int64_t *r = gr + REC * g;
            if (r[0] == 1) {
                vel_step(r, X, N, c->period);
                if (vel_finished(r)) python_next = 1;
                continue;
            }
            const double *buf = (const double *)(intptr_t)r[1];
            int64_t k = r[3], col0 = r[4], nc = r[5];
            const double *row = buf + (Py_ssize_t)k * 3 * nc;
            for (Py_ssize_t rr = 0; rr < 3; ++rr)
                memcpy(X + (3 + rr) * N + col0, row + rr * nc, nc * sizeof(double));
            r[3] = k + 1;
        }
        int ok = 1;
        for (Py_ssize_t j = 0; j < N; ++j) {
            e_prev[j] = e[j];
            double ej = qref[j] - c->pos[j];
            e[j] = ej;
            ii[j] = clip(ii[j] + ej, c->i_lo[j], c->i_hi[j]);
            double s = 0.0;
            for (Py_ssize_t r = 0; r < 6; ++r)
                s += X[r * N + j] * G[r * N + j];
            c->u[j] = clip(s, c->u_lo[j], c->u_hi[j]);
            double ae = fabs(ej);
            c->abs_e[j] = ae;
            if (ae > c->max_abs_e[j]) c->max_abs_e[j] = ae;
            int w = ae <= c->fe_eff[j];   /* false for NaN, as in numpy */
            c->within[j] = (uint8_t)w;
            ok &= w;
        }
        if (!ok || python_next) {  /* undo: the Python tick redoes it and handles the event */
            memcpy(c->pos, save_pos, N * sizeof(double));
            memcpy(c->pos_prev, save_prev, N * sizeof(double));
            memcpy(e, save_e, N * sizeof(double));
            memcpy(e_prev, save_ep, N * sizeof(double));
            memcpy(ii, save_i, N * sizeof(double));
            memcpy(c->max_abs_e, save_m, N * sizeof(double));
            for (Py_ssize_t r = 0; r < 3; ++r)
                memcpy(X + (3 + r) * N, save_ref + r * N, N * sizeof(double));
            for (Py_ssize_t g = 0; g < ng; ++g) {
                int64_t *r = gr + REC * g;
                if (r[0] == 0) {
                    r[3] -= 1;
                } else {
                    memcpy((double *)(intptr_t)r[1], save_vq[g], r[5] * sizeof(double));
                    memcpy((double *)(intptr_t)r[2], save_vv[g], r[5] * sizeof(double));
                }
            }
            for (Py_ssize_t j = 0; j < N; ++j) c->within[j] = 1;
            stop = ok ? 6 : 3;
            break;
        }
        if (any_latched) any_latched = release_switches(c);
        Py_ssize_t tick = tick0 + done;
        if (c->tr_t && tick % c->tr_decimate == 0 && tcount < c->tr_cap) {
            Py_ssize_t o = tcount * N;
            c->tr_t[tcount] = t0 + (double)done * c->period;
            for (Py_ssize_t j = 0; j < N; ++j) {
                c->tr_q[o + j] = c->pos[j];
                c->tr_qd[o + j] = (c->pos[j] - c->pos_prev[j]) / c->period;
                c->tr_qref[o + j] = qref[j];
                c->tr_qdref[o + j] = X[4 * N + j];
                c->tr_e[o + j] = e[j];
                c->tr_u[o + j] = c->u[j];
            }
            tcount += 1;
            if (tcount >= c->tr_cap && c->tr_stop_when_full) {
                if (c->step(c->plant_ctx) != 0) { done += 1; stop = 4; break; }
                done += 1;
                stop = 5;
                break;
            }
        }
        if (c->step(c->plant_ctx) != 0) { done += 1; stop = 4; break; }
    }
    return Py_BuildValue("nni", done, tcount, stop);
}

static PyMethodDef methods[] = {
    {"bind", bind, METH_VARARGS, "Bind the controller's buffers (addresses) and a native plant step."},
    {"bind_switches", bind_switches, METH_VARARGS, "Bind the monitor's switch bookkeeping arrays."},
    {"run", run, METH_VARARGS, "Run up to n plain servo ticks; returns (ticks_run, trace_count, stop)."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_servo",
                                    "The compiled servo tick of motion.control (see motion/control/fast.py).",
                                    -1, methods};

PyMODINIT_FUNC PyInit__servo(void) { return PyModule_Create(&module); }
