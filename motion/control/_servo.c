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

static double clip(double x, double lo, double hi) {
    /* numpy's clip: minimum(maximum(x, lo), hi) */
    x = x < lo ? lo : x;
    return x > hi ? hi : x;
}

/* run(ctx, groups, ngroups, n, tick0, t0, trace_count) -> (ticks_run, trace_count, stop)
 *
 * groups: address of an int64 array of ngroups records (buf_address, K, k, col0, ncols): the
 * buffered references of the busy groups, buf (K, 3, ncols) C-contiguous; k is updated in
 * place. tick0: the controller's tick count (trace decimation); t0: plant time [s] at the first
 * tick. stop: 0 = n ticks ran, 1 = a switch is active, 2 = a buffer ended, 3 = a following-error
 * trip (that tick was undone), 4 = the plant step refused, 5 = this tick filled the trace (a
 * thinning trace: the caller halves it and carries on). */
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
    const Py_ssize_t N = c->N;
    double *X = c->X, *G = c->G;
    double *e = X, *e_prev = X + N, *ii = X + 2 * N, *qref = X + 3 * N;
    double save_pos[MAXN], save_prev[MAXN], save_e[MAXN], save_ep[MAXN], save_i[MAXN], save_m[MAXN];
    double save_ref[3 * MAXN];
    Py_ssize_t done = 0;
    int stop = 0;
    for (; done < n; ++done) {
        /* plain tick only: no switch active (the caller checked that none is latched) */
        for (Py_ssize_t j = 0; j < 2 * N; ++j)
            if (c->sw[j]) { stop = 1; break; }
        if (stop) break;
        for (Py_ssize_t g = 0; g < ng; ++g)
            if (gr[5 * g + 2] >= gr[5 * g + 1]) { stop = 2; break; }
        if (stop) break;
        memcpy(save_pos, c->pos, N * sizeof(double));
        memcpy(save_prev, c->pos_prev, N * sizeof(double));
        memcpy(save_e, e, N * sizeof(double));
        memcpy(save_ep, e_prev, N * sizeof(double));
        memcpy(save_i, ii, N * sizeof(double));
        memcpy(save_m, c->max_abs_e, N * sizeof(double));
        for (Py_ssize_t r = 0; r < 3; ++r)
            memcpy(save_ref + r * N, X + (3 + r) * N, N * sizeof(double));

        for (Py_ssize_t j = 0; j < N; ++j) {
            c->pos_prev[j] = c->pos[j];
            c->pos[j] = c->enc[j] - c->offset[j];
        }
        for (Py_ssize_t g = 0; g < ng; ++g) {
            const double *buf = (const double *)(intptr_t)gr[5 * g];
            int64_t k = gr[5 * g + 2], col0 = gr[5 * g + 3], nc = gr[5 * g + 4];
            const double *row = buf + (Py_ssize_t)k * 3 * nc;
            for (Py_ssize_t r = 0; r < 3; ++r)
                memcpy(X + (3 + r) * N + col0, row + r * nc, nc * sizeof(double));
            gr[5 * g + 2] = k + 1;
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
        if (!ok) {  /* undo: the Python tick redoes it and handles the trip */
            memcpy(c->pos, save_pos, N * sizeof(double));
            memcpy(c->pos_prev, save_prev, N * sizeof(double));
            memcpy(e, save_e, N * sizeof(double));
            memcpy(e_prev, save_ep, N * sizeof(double));
            memcpy(ii, save_i, N * sizeof(double));
            memcpy(c->max_abs_e, save_m, N * sizeof(double));
            for (Py_ssize_t r = 0; r < 3; ++r)
                memcpy(X + (3 + r) * N, save_ref + r * N, N * sizeof(double));
            for (Py_ssize_t g = 0; g < ng; ++g) gr[5 * g + 2] -= 1;
            for (Py_ssize_t j = 0; j < N; ++j) c->within[j] = 1;
            stop = 3;
            break;
        }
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
    {"run", run, METH_VARARGS, "Run up to n plain servo ticks; returns (ticks_run, trace_count, stop)."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_servo",
                                    "The compiled servo tick of motion.control (see motion/control/fast.py).",
                                    -1, methods};

PyMODINIT_FUNC PyInit__servo(void) { return PyModule_Create(&module); }
