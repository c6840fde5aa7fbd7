/* The MuJoCo plant's servo period, compiled: the native step of sim.plant.MujocoPlant.
 *
 * Exactly what MujocoPlant.step(1) does in numpy (see sim/plant.py), in C, so that the control
 * core's compiled tick (motion/control/_servo.c) can call it through a function pointer:
 *
 *   every hold[j] ticks: held[j] = rint(u[j] * invq[j]) * q[j]   (the converters sample and
 *                                                               quantise their references)
 *   ctrl_P = held;  ctrl_I = held                                (the drives' speed references)
 *   while driving: the wheel kinematics -> the base's planar velocity (traction actuators)
 *   mj_step(m, d); k += 1
 *   z = P2 @ [qpos, 1]                                         (axis positions in counts, +-)
 *   enc = rint(z+) * res;  sw = z <= thr                        (encoders, limit switches)
 *
 * Why C: each of those numpy calls costs more in call overhead than its arithmetic, and the
 * MuJoCo step itself is ~9 us, so the Python plant added a third to every tick.
 *
 * mj_step comes from the libmujoco the mujoco package loaded (its address, from ctypes), the
 * model and data from MjModel._address / MjData._address: nothing is linked at build time.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>

typedef void (*mj_step_fn)(const void *m, void *d);

typedef struct {
    mj_step_fn mj_step;
    const void *m;
    void *d;
    Py_ssize_t N, nq;
    const double *u;
    double *ctrl_p, *ctrl_i;        /* (N,) views of d->ctrl */
    const double *q, *invq;         /* (N,) reference quantum [joint units/s] and 1/quantum */
    const int64_t *hold;            /* (N,) reference update interval [ticks] */
    double *held;                   /* (N,) the sampled references (shared with the Python plant) */
    int64_t k;                      /* plant tick */
    int driving;
    double *qpos, *qvel, *ctrl;     /* d->qpos, d->qvel, d->ctrl */
    Py_ssize_t w1, w2, steer_q, yaw_q, t0, t1, t2;
    double r, slip, drift, p1x, p1y, period;
    double phi, inv2c, odo;         /* traction state, synced with the Python plant */
    const double *P2;               /* (2N, nq + 1) */
    double *qx, *zf;                /* (nq + 1,), (2N,) */
    double *enc;
    const double *res, *thr;        /* (N,), (N, 2) */
    uint8_t *sw;                    /* (N, 2) */
} plant_ctx;

static int plant_step(void *vctx) {
    plant_ctx *c = (plant_ctx *)vctx;
    const Py_ssize_t N = c->N;
    if (c->k < 0) return 1;                     /* not synced */
    for (Py_ssize_t j = 0; j < N; ++j) {
        if (c->k % c->hold[j] == 0) {
            double t = c->u[j] * c->invq[j];
            t = nearbyint(t);
            c->held[j] = t * c->q[j];
        }
        double v = c->held[j];
        c->ctrl_p[j] = v;
        c->ctrl_i[j] = v;
    }
    if (c->driving) {
        const double *qv = c->qvel, *qp = c->qpos;
        double w1 = qv[c->w1], w2 = qv[c->w2];
        double phi = qp[c->steer_q];
        if (phi != c->phi) {
            c->phi = phi;
            double ex = cos(phi), ey = sin(phi);
            double cc = c->p1x * ey - c->p1y * ex;
            c->inv2c = fabs(cc) > 0.05 ? 0.5 / cc : 0.0;
        }
        double r = c->r * (1.0 - c->slip);
        double v = 0.5 * r * (w1 + w2);
        double omega = r * (w1 - w2) * c->inv2c;
        double a = qp[c->yaw_q] + phi;
        double hx = cos(a), hy = sin(a);
        double lat = c->drift * v;
        c->ctrl[c->t0] = v * hx - lat * hy;
        c->ctrl[c->t1] = v * hy + lat * hx;
        c->ctrl[c->t2] = omega;
        c->odo += 0.5 * c->r * (w1 + w2) * c->period;
    }
    c->mj_step(c->m, c->d);
    c->k += 1;
    const Py_ssize_t nq = c->nq, nc = nq + 1;
    for (Py_ssize_t j = 0; j < nq; ++j) c->qx[j] = c->qpos[j];
    for (Py_ssize_t r = 0; r < 2 * N; ++r) {
        const double *p = c->P2 + r * nc;
        double s = 0.0;
        for (Py_ssize_t j = 0; j < nc; ++j) s += p[j] * c->qx[j];
        c->zf[r] = s;
    }
    for (Py_ssize_t j = 0; j < N; ++j) {
        c->enc[j] = nearbyint(c->zf[2 * j]) * c->res[j];
        c->sw[2 * j] = c->zf[2 * j] <= c->thr[2 * j];
        c->sw[2 * j + 1] = c->zf[2 * j + 1] <= c->thr[2 * j + 1];
    }
    return 0;
}

static void ctx_free(PyObject *cap) {
    PyMem_Free(PyCapsule_GetPointer(cap, "wallbuilder.plant_ctx"));
}

static plant_ctx *get(PyObject *cap) {
    return (plant_ctx *)PyCapsule_GetPointer(cap, "wallbuilder.plant_ctx");
}

static void *as_ptr(PyObject *o) { return o == Py_None ? NULL : PyLong_AsVoidPtr(o); }

static PyObject *new_ctx(PyObject *self, PyObject *noargs) {
    plant_ctx *c = PyMem_Calloc(1, sizeof(plant_ctx));
    if (!c) return PyErr_NoMemory();
    c->phi = NAN;
    PyObject *cap = PyCapsule_New(c, "wallbuilder.plant_ctx", ctx_free);
    if (!cap) PyMem_Free(c);
    return cap;
}

/* bind(ctx, mj_step, m, d, N, nq, u, ctrl_p, ctrl_i, (q, invq, hold, held), qpos, qvel, ctrl,
 *      (w1, w2, steer_q, yaw_q, t0, t1, t2), r, p1x, p1y, period, P2, qx, zf, enc, res, thr, sw)
 * Addresses (ints) of buffers the Python plant keeps alive; called again after every
 * recompile (new model and data). */
static PyObject *bind(PyObject *self, PyObject *args) {
    PyObject *cap, *o[20];
    Py_ssize_t N, nq, ix[7];
    double r, p1x, p1y, period;
    if (!PyArg_ParseTuple(args, "OOOOnnOOO(OOOO)OOO(nnnnnnn)ddddOOOOOOO", &cap, &o[0], &o[1], &o[2], &N, &nq,
                          &o[3], &o[4], &o[5], &o[6], &o[17], &o[18], &o[19], &o[7], &o[8], &o[9],
                          &ix[0], &ix[1], &ix[2], &ix[3], &ix[4], &ix[5], &ix[6], &r, &p1x, &p1y, &period,
                          &o[10], &o[11], &o[12], &o[13], &o[14], &o[15], &o[16]))
        return NULL;
    plant_ctx *c = get(cap);
    if (!c) return NULL;
    if (N <= 0 || nq <= 0) {
        PyErr_SetString(PyExc_ValueError, "plant step: N and nq must be > 0");
        return NULL;
    }
    void *p[20];
    for (int j = 0; j < 20; ++j) {
        p[j] = as_ptr(o[j]);
        if (PyErr_Occurred()) return NULL;
        if (!p[j]) {
            PyErr_Format(PyExc_ValueError, "plant step: buffer %d has a null address", j);
            return NULL;
        }
    }
    c->mj_step = (mj_step_fn)p[0];
    c->m = p[1]; c->d = p[2];
    c->N = N; c->nq = nq;
    c->u = p[3]; c->ctrl_p = p[4]; c->ctrl_i = p[5];
    c->q = p[6]; c->invq = p[17]; c->hold = p[18]; c->held = p[19];
    for (Py_ssize_t j = 0; j < N; ++j)
        if (c->hold[j] <= 0) {
            PyErr_SetString(PyExc_ValueError, "plant step: every reference hold must be >= 1 tick");
            return NULL;
        }
    c->qpos = p[7]; c->qvel = p[8]; c->ctrl = p[9];
    c->w1 = ix[0]; c->w2 = ix[1]; c->steer_q = ix[2]; c->yaw_q = ix[3];
    c->t0 = ix[4]; c->t1 = ix[5]; c->t2 = ix[6];
    c->r = r; c->p1x = p1x; c->p1y = p1y; c->period = period;
    c->P2 = p[10]; c->qx = p[11]; c->zf = p[12]; c->enc = p[13]; c->res = p[14]; c->thr = p[15];
    c->sw = p[16];
    Py_RETURN_NONE;
}

/* sync(ctx, k, driving, slip, drift, phi, inv2c, odo): the Python plant's state in */
static PyObject *sync_state(PyObject *self, PyObject *args) {
    PyObject *cap;
    long long k;
    int driving;
    double slip, drift, phi, inv2c, odo;
    if (!PyArg_ParseTuple(args, "OLpddddd", &cap, &k, &driving, &slip, &drift, &phi, &inv2c, &odo))
        return NULL;
    plant_ctx *c = get(cap);
    if (!c) return NULL;
    c->k = k; c->driving = driving;
    c->slip = slip; c->drift = drift; c->phi = phi; c->inv2c = inv2c; c->odo = odo;
    Py_RETURN_NONE;
}

/* state(ctx) -> (k, phi, inv2c, odo): the native steps' state out */
static PyObject *read_state(PyObject *self, PyObject *capo) {
    plant_ctx *c = get(capo);
    if (!c) return NULL;
    return Py_BuildValue("Lddd", (long long)c->k, c->phi, c->inv2c, c->odo);
}

/* addresses(ctx) -> (step function, ctx): for the control core's kernel */
static PyObject *addresses(PyObject *self, PyObject *capo) {
    plant_ctx *c = get(capo);
    if (!c) return NULL;
    return Py_BuildValue("NN", PyLong_FromVoidPtr((void *)&plant_step), PyLong_FromVoidPtr((void *)c));
}

/* step(ctx, n) -> int: n native steps from Python (tests; returns the count done) */
static PyObject *step_n(PyObject *self, PyObject *args) {
    PyObject *cap;
    Py_ssize_t n;
    if (!PyArg_ParseTuple(args, "On", &cap, &n)) return NULL;
    plant_ctx *c = get(cap);
    if (!c) return NULL;
    Py_ssize_t i = 0;
    for (; i < n; ++i)
        if (plant_step(c)) break;
    return PyLong_FromSsize_t(i);
}

static PyMethodDef methods[] = {
    {"new_ctx", new_ctx, METH_NOARGS, "A new, unbound plant context (capsule)."},
    {"bind", bind, METH_VARARGS, "Bind the model, data and the plant's buffers (addresses)."},
    {"sync", sync_state, METH_VARARGS, "Copy the Python plant's tick and traction state in."},
    {"state", read_state, METH_O, "(k, phi, inv2c, odometry) after native steps."},
    {"addresses", addresses, METH_O, "(step function address, context address)."},
    {"step", step_n, METH_VARARGS, "Run n native steps (for tests)."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_plantstep",
                                    "The compiled servo period of sim.plant.MujocoPlant.", -1, methods};

/* ABI: the bind() signature's version; sim/plant.py refuses a build of another one (a stale
 * extension falls back to the Python step instead of failing inside bind). 2: the converters'
 * reference sampling (q, invq, hold, held) replaced the ripple table. */
#define PLANTSTEP_ABI 2

PyMODINIT_FUNC PyInit__plantstep(void) {
    PyObject *m = PyModule_Create(&module);
    if (m && PyModule_AddIntConstant(m, "ABI", PLANTSTEP_ABI) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
