/*
 * Compiled kernels of urr2rru (optional, like _ikkernel.c): fused loops over poses or
 * input sets for the transmission indices (§7), the velocity matrices (§4), the
 * forward-singularity measures (§5), the workspace search (§6) and the forward kinematics
 * (§3.2).
 *
 * Every function here is a deliberate second copy of a numpy/Python reference in the
 * package, held to it by a parity test (tests/test_*_kernel.py):
 *   transmission      <- urr2rru.transmission.transmission_indices(backend="numpy")
 *   velocity          <- urr2rru.velocity.velocity_matrices(backend="numpy")
 *   singularity_*     <- urr2rru.singularity.forward_measures(backend="numpy")
 *   workspace_*       <- urr2rru.workspace.search._search_block (backend="numpy")
 *   fk_sextics        <- urr2rru.position.forward.pair_resultants
 *   fk_solve          <- urr2rru.position.forward.forward_kinematics_batch(backend="numpy")
 * The chords of eq 19 and their derivatives are those of
 * urr2rru.geometry.chord_components / chord_derivative_components, the links those of
 * urr2rru.geometry.branch_links, the reach limit K2_LIMIT = -2 STRETCH_TOLERANCE that of
 * urr2rru.geometry.STRETCH_TOLERANCE (exported, held to it by a test).
 *
 * The arithmetic is plain IEEE (no -ffast-math); NaN propagates as in numpy (the
 * min/max/clip helpers below keep NaN where fmin/fmax would drop it). tan, atan2,
 * acos and cos are declared SIMD-callable so that GCC vectorizes the pose loops with
 * glibc's libmvec (within 4 ulp); target_clones builds AVX-512, AVX2 and baseline
 * versions. No Python object is touched inside a loop, which runs without the GIL,
 * so blocks can run on several threads.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((simd("notinbranch"))) double atan2(double, double);
__attribute__((simd("notinbranch"))) double tan(double);
__attribute__((simd("notinbranch"))) double acos(double);
__attribute__((simd("notinbranch"))) double cos(double);
#define CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define CLONES
#endif

#define ALWAYS __attribute__((always_inline))
#define PI 3.141592653589793
#define TWO_PI 6.283185307179586

/* urr2rru.geometry.STRETCH_TOLERANCE: a chord up to 2l (1 + tol) long is fully stretched,
   a longer one out of reach. As in _ikkernel.c and geometry.branch_links the test is on
   k2 = 4l^2 / r^2 - 1 >= K2_LIMIT (r <= 2l (1 + tol) to first order); r = 0 (k2 = inf)
   is out of reach too (the branch angle is undefined). Both exported, held to the Python
   constant by a test. */
#define STRETCH_TOLERANCE 1e-12
#define K2_LIMIT (-2.0 * STRETCH_TOLERANCE)
static inline int out_of_reach(double four_l2, double r2)
{
    double k2 = four_l2 / r2 - 1.0;
    return !((k2 >= K2_LIMIT) & (k2 < HUGE_VAL));
}

/* numpy's minimum/maximum: NaN if either argument is NaN */
static inline double pmin(double a, double b) { return (a < b || a != a) ? a : b; }
static inline double pmax(double a, double b) { return (a > b || a != a) ? a : b; }
/* numpy's fmax: the larger of the two, NaN only if both are (a select, not a libm call,
   so that the pose loops stay vectorized) */
static inline double nmax(double a, double b) { return (a > b || b != b) ? a : b; }
/* numpy's clip(x, lo, hi) and maximum(x, 0): NaN stays NaN */
static inline double pclip(double x, double lo, double hi) { return x > hi ? hi : (x < lo ? lo : x); }
static inline double pos(double x) { return x < 0.0 ? 0.0 : x; }

/* cos x, sin x from t = tan(x/2): one tan instead of a sin and a cos (as _ikkernel.c) */
static inline ALWAYS void half_angle(double x, double *c, double *s)
{
    double t = tan(0.5 * x), d = 2.0 / (1.0 + t * t);
    *c = d - 1.0;
    *s = t * d;
}

/* ------------------------------------------------------------------------- */
/* Buffers                                                                    */
/* ------------------------------------------------------------------------- */

typedef struct {
    Py_buffer view;
    int held;
} Buf;

/* A contiguous float64 (or int8 with itemsize 1) buffer of exactly n items; None -> NULL */
static int get_buffer(PyObject *obj, Buf *b, Py_ssize_t n, Py_ssize_t itemsize, int writable,
                      const char *name)
{
    b->held = 0;
    if (obj == Py_None) return 1;
    int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, &b->view, flags) < 0) return 0;
    b->held = 1;
    if (b->view.itemsize != itemsize || b->view.len != n * itemsize) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd contiguous items of %zd bytes", name,
                     n, itemsize);
        return 0;
    }
    return 1;
}

static void release(Buf *b, int count)
{
    for (int i = 0; i < count; i++)
        if (b[i].held) PyBuffer_Release(&b[i].view);
}

#define DPTR(b) ((b).held ? (double *)(b).view.buf : NULL)

/* Splits args into count objects o[0..count) (the arrays) and the rest, parsed with the
   format `tail` (PyArg_ParseTuple's) into the pointers that follow. */
static int unpack(PyObject *args, int count, PyObject **o, const char *tail, ...)
{
    if (!PyTuple_Check(args) || PyTuple_GET_SIZE(args) < count) {
        PyErr_Format(PyExc_TypeError, "expected at least %d arguments", count);
        return 0;
    }
    for (int j = 0; j < count; j++) o[j] = PyTuple_GET_ITEM(args, j);
    PyObject *rest = PyTuple_GetSlice(args, count, PyTuple_GET_SIZE(args));
    if (rest == NULL) return 0;
    va_list va;
    va_start(va, tail);
    int ok = PyArg_VaParse(rest, tail, va);
    va_end(va);
    Py_DECREF(rest);
    return ok;
}

/* The buffers of o[0..count): sizes[j] items of items[j] bytes (items NULL: float64),
   writable from index first_out on, None allowed where bit j of may_be_none is set.
   Returns 1, or 0 with an exception set (release() the held ones either way). */
static int get_buffers(PyObject *const *o, Buf *b, int count, const Py_ssize_t *sizes,
                       const Py_ssize_t *items, int first_out, unsigned may_be_none,
                       const char *name)
{
    memset(b, 0, (size_t)count * sizeof *b);
    for (int j = 0; j < count; j++) {
        if (!get_buffer(o[j], &b[j], sizes[j], items ? items[j] : 8, j >= first_out, name))
            return 0;
        if (!b[j].held && !((may_be_none >> j) & 1u)) {
            PyErr_Format(PyExc_ValueError, "%s: argument %d must not be None", name, j);
            return 0;
        }
    }
    return 1;
}

/* Length of a 1-d input buffer (float64) */
static Py_ssize_t length_of(PyObject *obj)
{
    Py_buffer v;
    if (PyObject_GetBuffer(obj, &v, PyBUF_C_CONTIGUOUS) < 0) return -1;
    Py_ssize_t n = v.len / (Py_ssize_t)sizeof(double);
    PyBuffer_Release(&v);
    return n;
}

/* A loop over n poses (or input sets): ptr[j] the buffers (NULL for None), d = (l, e1,
   e2), s the mode signs (NULL without); returns the number of poses out of reach. */
typedef Py_ssize_t (*PoseLoop)(void *const *ptr, Py_ssize_t n, const double d[3],
                               const double *s);

/* The Python call of a PoseLoop: (arrays[0..count), l, e1, e2[, signs]). Array j holds
   per_pose[j] items of items[j] bytes a pose (items NULL: float64; n = its length /
   per_pose[0]), writable from first_out on, None allowed where bit j of may_be_none is
   set; the loop runs without the GIL. Returns its count. */
static PyObject *call_pose_loop(PyObject *args, int count, const Py_ssize_t *per_pose,
                                const Py_ssize_t *items, int first_out, unsigned may_be_none,
                                int with_signs, const char *name, PoseLoop loop)
{
    PyObject *o[16];
    Buf b[16];
    double d[3], s[4];
    Py_ssize_t sizes[16], bad = 0;
    int parsed = with_signs ? unpack(args, count, o, "ddd(dddd)", &d[0], &d[1], &d[2], &s[0],
                                     &s[1], &s[2], &s[3])
                            : unpack(args, count, o, "ddd", &d[0], &d[1], &d[2]);
    if (!parsed) return NULL;
    Py_ssize_t n = length_of(o[0]);
    if (n < 0) return NULL;
    n /= per_pose[0];
    for (int j = 0; j < count; j++) sizes[j] = per_pose[j] * n;
    int ok = get_buffers(o, b, count, sizes, items, first_out, may_be_none, name);
    if (ok) {
        void *ptr[16];
        for (int j = 0; j < count; j++) ptr[j] = b[j].held ? b[j].view.buf : NULL;
        Py_BEGIN_ALLOW_THREADS
        bad = loop(ptr, n, d, with_signs ? s : NULL);
        Py_END_ALLOW_THREADS
    }
    release(b, count);
    return ok ? PyLong_FromSsize_t(bad) : NULL;
}

/* ------------------------------------------------------------------------- */
/* Chords of eq 19 (geometry.branch_chords) and their derivatives             */
/* (velocity.chord_derivatives), written out per branch                       */
/* ------------------------------------------------------------------------- */

typedef struct {
    double h[4], v[4];          /* chord B_i -> A_i in the branch plane */
    double dh[4][3], dv[4][3];  /* d(h, v)/d(beta, gamma, z0) */
    double z_tan_beta;          /* x0 = z0 tan(beta) */
} Chords;

static inline ALWAYS void chords(double cb, double sb, double cg, double sg, double z, double e1,
                          double e2, Chords *c)
{
    double sec = 1.0 / cb, tb = sb * sec, w = z * sec, x0 = z * tb;
    double wtb = z * sb * sec * sec, zsec2 = z * sec * sec;
    double h12 = e2 - e1 * cg, h34 = e2 - e1 * cb;
    c->z_tan_beta = x0;
    c->h[0] = h12;        c->v[0] = w - e1 * sg;
    c->h[1] = h12;        c->v[1] = w + e1 * sg;
    c->h[2] = h34 + x0;   c->v[2] = z + e1 * sb;
    c->h[3] = h34 - x0;   c->v[3] = z - e1 * sb;
    for (int i = 0; i < 2; i++) {
        c->dh[i][0] = 0.0;  c->dh[i][1] = e1 * sg;  c->dh[i][2] = 0.0;
        c->dv[i][0] = wtb;  c->dv[i][1] = (i == 0 ? -e1 : e1) * cg;  c->dv[i][2] = sec;
    }
    c->dh[2][0] = e1 * sb + zsec2;  c->dh[2][1] = 0.0;  c->dh[2][2] = tb;
    c->dv[2][0] = e1 * cb;          c->dv[2][1] = 0.0;  c->dv[2][2] = 1.0;
    c->dh[3][0] = e1 * sb - zsec2;  c->dh[3][1] = 0.0;  c->dh[3][2] = -tb;
    c->dv[3][0] = -e1 * cb;         c->dv[3][1] = 0.0;  c->dv[3][2] = 1.0;
}

/* ------------------------------------------------------------------------- */
/* Transmission (§7): lambda^2 (4), eta^2 (6 x 2) and the locks' sines (6) at one pose */
/* ------------------------------------------------------------------------- */

/* Written with macros on scalars (constant indices) so that GCC keeps the pose in
   registers and vectorizes the pose loop. */
typedef struct { double lam2[4], eta2[12], sin2[6]; int bad; } Transmission;

/* N_k = c_k . dc_k/dx, component j (d r_k / dx times r_k), scaled by its largest
   component (precomputed in n[k][j]: x_O and the sines do not depend on the scale, and
   products of the normals of a platform in the base plane, z0 ~ 1e-300, do not underflow) */
#define NK(k, j) (n[k][j])

/* eta_k^2 = (N_k . x)^2 / (r_k^2 |v_A_k|^2); the plane of branches 1, 2 (k < 2) turns
   with beta, adding (v_k x_beta)^2 to |v_A_k|^2 */
#define ETA2(slot, k, x0, x1, x2)                                                      \
    {                                                                                  \
        double a_ = c.dh[k][0] * (x0) + c.dh[k][1] * (x1) + c.dh[k][2] * (x2);         \
        double d_ = c.dv[k][0] * (x0) + c.dv[k][1] * (x1) + c.dv[k][2] * (x2);         \
        double s2_ = a_ * a_ + d_ * d_;                                                \
        if ((k) < 2) s2_ += (c.v[k] * (x0)) * (c.v[k] * (x0));                         \
        double p_ = c.h[k] * a_ + c.v[k] * d_;                                         \
        t.eta2[slot] = (p_ * p_) / (r2[k] * s2_);                                      \
    }

/* The squared sine of the angle between the dimensionless normals (N_b, N_g, l N_z) of
   branches i and j (slot m of t.sin2), and u = N_i x N_j */
#define SINE(m, i, j, u)                                                               \
    double u##0, u##1, u##2;                                                           \
    {                                                                                  \
        double a0 = NK(i, 0), a1 = NK(i, 1), a2 = NK(i, 2);                            \
        double d0 = NK(j, 0), d1 = NK(j, 1), d2 = NK(j, 2);                            \
        u##0 = a1 * d2 - a2 * d1; u##1 = a2 * d0 - a0 * d2; u##2 = a0 * d1 - a1 * d0;  \
        double na = a0 * a0 + a1 * a1 + l2 * a2 * a2, nd = d0 * d0 + d1 * d1 + l2 * d2 * d2; \
        t.sin2[m] = (l2 * (u##0 * u##0 + u##1 * u##1) + u##2 * u##2) / (na * nd);      \
    }

/* x_O = N_i x N_j of the lock (i, j), NaN where the sine is at most PARALLEL = 1e-8
   (the lock leaves two freedoms: a rank-deficient 5-system) */
#define CROSS(x, m, i, j)                                                              \
    SINE(m, i, j, x##u)                                                                \
    double x##f = t.sin2[m] <= 1e-16 ? NAN : 1.0;                                      \
    double x##0 = x##u0 * x##f, x##1 = x##u1 * x##f, x##2 = x##u2 * x##f;

/* The lock (i, j) with x_O = N_i x N_j (sine slot m) and its driving branches k1, k2
   (eta slots e1, e2) */
#define LOCK(x, m, i, j, e1, k1, e2, k2)                                               \
    CROSS(x, m, i, j)                                                                  \
    ETA2(e1, k1, x##0, x##1, x##2)                                                     \
    ETA2(e2, k2, x##0, x##1, x##2)

/* bad: some branch out of reach (out_of_reach) */
static inline ALWAYS Transmission transmission_pose(double b, double g, double z, double l,
                                                    double e1, double e2, int want_sines)
{
    double cb, sb, cg, sg;
    half_angle(b, &cb, &sb);
    half_angle(g, &cg, &sg);
    Chords c;
    chords(cb, sb, cg, sg, z, e1, e2, &c);
    const double four_l2 = 4.0 * l * l, l2 = l * l;
    Transmission t;
    double r2[4];
    r2[0] = c.h[0] * c.h[0] + c.v[0] * c.v[0];
    r2[1] = c.h[1] * c.h[1] + c.v[1] * c.v[1];
    r2[2] = c.h[2] * c.h[2] + c.v[2] * c.v[2];
    r2[3] = c.h[3] * c.h[3] + c.v[3] * c.v[3];
    t.bad = out_of_reach(four_l2, r2[0]) | out_of_reach(four_l2, r2[1]) |
            out_of_reach(four_l2, r2[2]) | out_of_reach(four_l2, r2[3]);
    t.lam2[0] = pos(1.0 - r2[0] / four_l2);
    t.lam2[1] = pos(1.0 - r2[1] / four_l2);
    t.lam2[2] = pos(1.0 - r2[2] / four_l2);
    t.lam2[3] = pos(1.0 - r2[3] / four_l2);
    double n[4][3];
    for (int k = 0; k < 4; k++) {
        double n0 = c.h[k] * c.dh[k][0] + c.v[k] * c.dv[k][0];
        double n1 = c.h[k] * c.dh[k][1] + c.v[k] * c.dv[k][1];
        double n2 = c.h[k] * c.dh[k][2] + c.v[k] * c.dv[k][2];
        double big = fabs(n0) > fabs(n1) ? fabs(n0) : fabs(n1);
        big = fabs(n2) > big ? fabs(n2) : big;
        double inv = 1.0 / big;
        n[k][0] = n0 * inv; n[k][1] = n1 * inv; n[k][2] = n2 * inv;
    }
    /* lock 1, 2: rotation about Y through O, x_O = (1, 0, -z0 tan beta) */
    ETA2(0, 2, 1.0, 0.0, -c.z_tan_beta)
    ETA2(1, 3, 1.0, 0.0, -c.z_tan_beta)
    /* locks (i, j) with x_O = N_i x N_j: sine slot, then eta slots of the driving k */
    LOCK(x13, 1, 0, 2, 2, 1, 3, 3)
    LOCK(x14, 2, 0, 3, 4, 1, 5, 2)
    LOCK(x23, 3, 1, 2, 6, 0, 7, 3)
    LOCK(x24, 4, 1, 3, 8, 0, 9, 2)
    /* lock 3, 4: rotation about u, x_O = (0, 1, 0) */
    ETA2(10, 0, 0.0, 1.0, 0.0)
    ETA2(11, 1, 0.0, 1.0, 0.0)
    if (want_sines) {  /* the locks 1-2 and 3-4: x_O fixed, the sine only reported */
        SINE(0, 0, 1, n12)
        SINE(5, 2, 3, n34)
        (void)n120; (void)n121; (void)n122; (void)n340; (void)n341; (void)n342;
    } else {
        t.sin2[0] = t.sin2[5] = 0.0;
    }
    return t;
}

/* Interleaved outputs (lam[4 i + k], eta[12 i + k], sine[6 i + k]) keep GCC from
   vectorizing the pose loop, so each chunk of poses is computed into unit-stride rows
   first and then interleaved by a copy loop. */
#define CHUNK 256

CLONES
static Py_ssize_t transmission_full(const double *restrict b, const double *restrict g,
                                    const double *restrict z, double *restrict lam,
                                    double *restrict eta, double *restrict sine, Py_ssize_t n,
                                    double l, double e1, double e2)
{
    Py_ssize_t bad = 0;
    double rows[22][CHUNK];
    for (Py_ssize_t s = 0; s < n; s += CHUNK) {
        Py_ssize_t m = n - s < CHUNK ? n - s : CHUNK;
        const double *bs = b + s, *gs = g + s, *zs = z + s;
        for (Py_ssize_t i = 0; i < m; i++) {
            Transmission t = transmission_pose(bs[i], gs[i], zs[i], l, e1, e2, 1);
            bad += t.bad;
            double nan_if = t.bad ? NAN : 1.0;
            rows[0][i] = sqrt(t.lam2[0]) * nan_if;
            rows[1][i] = sqrt(t.lam2[1]) * nan_if;
            rows[2][i] = sqrt(t.lam2[2]) * nan_if;
            rows[3][i] = sqrt(t.lam2[3]) * nan_if;
#define ROW_ETA(k) rows[4 + (k)][i] = sqrt(t.eta2[k]) * nan_if;
            ROW_ETA(0) ROW_ETA(1) ROW_ETA(2) ROW_ETA(3) ROW_ETA(4) ROW_ETA(5)
            ROW_ETA(6) ROW_ETA(7) ROW_ETA(8) ROW_ETA(9) ROW_ETA(10) ROW_ETA(11)
#undef ROW_ETA
#define ROW_SINE(k) rows[16 + (k)][i] = sqrt(t.sin2[k]) * nan_if;
            ROW_SINE(0) ROW_SINE(1) ROW_SINE(2) ROW_SINE(3) ROW_SINE(4) ROW_SINE(5)
#undef ROW_SINE
        }
        for (Py_ssize_t i = 0; i < m; i++) {
            for (int k = 0; k < 4; k++) lam[4 * (s + i) + k] = rows[k][i];
            for (int k = 0; k < 12; k++) eta[12 * (s + i) + k] = rows[4 + k][i];
            for (int k = 0; k < 6; k++) sine[6 * (s + i) + k] = rows[16 + k][i];
        }
    }
    return bad;
}

/* Gamma of the paper's reading (min over everything) and of the best-combination
   reading (min(min lambda, max over the defined combinations of min eta: fmax, as
   numpy.fmax (nmax), ignores the NaN of a lock that leaves two freedoms)), from the squares. */
CLONES
static Py_ssize_t transmission_gamma(const double *restrict b, const double *restrict g,
                                     const double *restrict z, double *restrict paper,
                                     double *restrict best, Py_ssize_t n, double l, double e1,
                                     double e2)
{
    Py_ssize_t bad = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        Transmission t = transmission_pose(b[i], g[i], z[i], l, e1, e2, 0);
        bad += t.bad;
        const double *e = t.eta2;
        double lmin = pmin(pmin(t.lam2[0], t.lam2[1]), pmin(t.lam2[2], t.lam2[3]));
        double c0 = pmin(e[0], e[1]), c1 = pmin(e[2], e[3]), c2 = pmin(e[4], e[5]);
        double c3 = pmin(e[6], e[7]), c4 = pmin(e[8], e[9]), c5 = pmin(e[10], e[11]);
        double emin = pmin(pmin(pmin(c0, c1), pmin(c2, c3)), pmin(c4, c5));
        double emax = nmax(nmax(nmax(c0, c1), nmax(c2, c3)), nmax(c4, c5));
        double nan_if = t.bad ? NAN : 1.0;
        paper[i] = sqrt(pmin(lmin, emin)) * nan_if;
        best[i] = sqrt(pmin(lmin, emax)) * nan_if;
    }
    return bad;
}

static Py_ssize_t transmission_poses(void *const *p, Py_ssize_t n, const double d[3],
                                     const double *s)
{
    Py_ssize_t bad = 0;
    (void)s;
    if (p[3] && p[4] && p[5])
        bad = transmission_full(p[0], p[1], p[2], p[3], p[4], p[5], n, d[0], d[1], d[2]);
    if (p[6] && p[7])
        bad = transmission_gamma(p[0], p[1], p[2], p[6], p[7], n, d[0], d[1], d[2]);
    return bad;
}

static PyObject *py_transmission(PyObject *self, PyObject *args)
{
    static const Py_ssize_t per_pose[8] = {1, 1, 1, 4, 12, 6, 1, 1};
    (void)self;
    return call_pose_loop(args, 8, per_pose, NULL, 3, 0xF8u, 0, "transmission",
                          transmission_poses);
}

/* ------------------------------------------------------------------------- */
/* Velocity (§4): T, G, J, G_actuated, J_actuated, theta, joint, reach         */
/* ------------------------------------------------------------------------- */

static const double BRANCH_SIGN[4] = {1.0, -1.0, 1.0, 1.0};

/* Rows of the velocity chunk: T (0-3), G (4-15), J (16-27), G_actuated (28-39),
   J_actuated (40-51), theta (52-55), joint (56-59), reach (60-63). */
enum { V_T = 0, V_G = 4, V_J = 16, V_GA = 28, V_JA = 40, V_TH = 52, V_JT = 56, V_R = 60,
       V_ROWS = 64 };

/* One branch k of the velocity matrices at pose i (macro: constant k, scalars). */
#define VELOCITY_BRANCH(k, sk, sigma)                                                  \
    {                                                                                  \
        double h = c.h[k], v = c.v[k];                                                 \
        double r2_ = h * h + v * v, r = sqrt(r2_), ratio = r / two_l;                  \
        int u = out_of_reach(four_l2, r2_);                                            \
        bad += u;                                                                      \
        rows[V_R + k][i] = ratio;                                                      \
        double nan_if = u ? NAN : 1.0;                                                 \
        h *= nan_if;                                                                   \
        v *= nan_if;                                                                   \
        double q = sqrt(pos(four_l2 - r * r));                                         \
        double kk = (sk) * q / r;                                                      \
        double ph = 0.5 * (h - kk * v), pv = 0.5 * (v + kk * h);                       \
        double t = (sigma) * (sk) * r * q / 2.0;                                       \
        double inv_t = 1.0 / t, inv_a = 2.0 * (sk) / (r * q);                          \
        rows[V_T + k][i] = t * nan_if;                                                 \
        VELOCITY_COLUMN(k, 0) VELOCITY_COLUMN(k, 1) VELOCITY_COLUMN(k, 2)              \
        /* the distal link turns from the chord by the half fold delta = acos(r / 2l): \
           psi_d = atan2(v, h) - s delta (theta23 = pi - psi_2), wrapped to (-pi, pi]; \
           joint = psi_d - psi_p = -2 s delta */                                       \
        if (angles) {                                                                  \
            double delta = acos(ratio > 1.0 ? 1.0 : ratio);                            \
            double psi_d = atan2(v, h) - (sk) * delta;                                 \
            double th = (sigma) > 0 ? psi_d : PI - psi_d;                              \
            rows[V_TH + k][i] = th > PI ? th - TWO_PI : (th <= -PI ? th + TWO_PI : th);\
            rows[V_JT + k][i] = -2.0 * (sk) * delta * nan_if;                          \
        }                                                                              \
    }

#define VELOCITY_COLUMN(k, j)                                                          \
    {                                                                                  \
        double gp = ph * c.dh[k][j] + pv * c.dv[k][j];                                 \
        double ga = h * c.dh[k][j] + v * c.dv[k][j];                                   \
        rows[V_G + 3 * (k) + (j)][i] = gp;                                             \
        rows[V_GA + 3 * (k) + (j)][i] = ga;                                            \
        rows[V_J + 3 * (k) + (j)][i] = gp * inv_t;                                     \
        rows[V_JA + 3 * (k) + (j)][i] = ga * inv_a;                                    \
    }

/* Copy the rows of a chunk into the interleaved outputs. The outputs (512 bytes a pose)
   do not fit in the cache: non-temporal stores (SSE2, 16 bytes; numpy's buffers are
   16-byte aligned, checked) write them without reading the lines first. */
#if defined(__SSE2__)
#include <emmintrin.h>
#define STREAM_FENCE() _mm_sfence()
static inline void store_pairs(double *restrict dst, const double *restrict a,
                               const double *restrict b, int pairs, Py_ssize_t i, int aligned)
{
    /* dst[2j], dst[2j + 1] = a[j][i], b[j][i] for j < pairs, a and b rows of CHUNK */
    for (int j = 0; j < pairs; j++) {
        __m128d v = _mm_set_pd(b[(Py_ssize_t)j * 2 * CHUNK + i], a[(Py_ssize_t)j * 2 * CHUNK + i]);
        if (aligned) _mm_stream_pd(dst + 2 * j, v);
        else _mm_storeu_pd(dst + 2 * j, v);
    }
}
#else
#define STREAM_FENCE() ((void)0)
static inline void store_pairs(double *restrict dst, const double *restrict a,
                               const double *restrict b, int pairs, Py_ssize_t i, int aligned)
{
    (void)aligned;
    for (int j = 0; j < pairs; j++) {
        dst[2 * j] = a[(Py_ssize_t)j * 2 * CHUNK + i];
        dst[2 * j + 1] = b[(Py_ssize_t)j * 2 * CHUNK + i];
    }
}
#endif

static void interleave_velocity(double rows[V_ROWS][CHUNK], Py_ssize_t m, Py_ssize_t st,
                                double *T, double *G, double *J, double *Ga, double *Ja,
                                double *theta, double *joint, double *reach)
{
    double *outs[8] = {T, G, J, Ga, Ja, theta, joint, reach};
    const int first[8] = {V_T, V_G, V_J, V_GA, V_JA, V_TH, V_JT, V_R};
    const int width[8] = {4, 12, 12, 12, 12, 4, 4, 4};
    for (int f = 0; f < 8; f++) {
        if (!outs[f]) continue; /* not asked for (None) */
        double *dst = outs[f] + width[f] * st;
        int aligned = ((uintptr_t)dst % 16) == 0;
        const double *a = rows[first[f]], *b = rows[first[f] + 1];
        for (Py_ssize_t i = 0; i < m; i++)
            store_pairs(dst + width[f] * i, a, b, width[f] / 2, i, aligned);
    }
}

/* The pose loop of the velocity matrices; angles = 0 skips theta and joint (their acos and
   atan2, half the loop's time: input_jacobian asks for J alone). Inlined with a constant
   flag into the two loops below, each vectorized on its own. */
static inline ALWAYS Py_ssize_t velocity_body(
    const double *restrict b, const double *restrict g, const double *restrict z,
    double *restrict T, double *restrict G, double *restrict J, double *restrict Ga,
    double *restrict Ja, double *restrict theta, double *restrict joint, double *restrict reach,
    Py_ssize_t n, double l, double e1, double e2, const double s[4], const int angles)
{
    const double two_l = 2.0 * l, four_l2 = 4.0 * l * l;
    const double s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
    Py_ssize_t bad = 0;
    double rows[V_ROWS][CHUNK];
    for (Py_ssize_t st = 0; st < n; st += CHUNK) {
        Py_ssize_t m = n - st < CHUNK ? n - st : CHUNK;
        const double *bs = b + st, *gs = g + st, *zs = z + st;
        for (Py_ssize_t i = 0; i < m; i++) {
            double cb, sb, cg, sg;
            half_angle(bs[i], &cb, &sb);
            half_angle(gs[i], &cg, &sg);
            Chords c;
            chords(cb, sb, cg, sg, zs[i], e1, e2, &c);
            VELOCITY_BRANCH(0, s0, 1.0)
            VELOCITY_BRANCH(1, s1, -1.0)
            VELOCITY_BRANCH(2, s2, 1.0)
            VELOCITY_BRANCH(3, s3, 1.0)
        }
        interleave_velocity(rows, m, st, T, G, J, Ga, Ja, theta, joint, reach);
    }
    STREAM_FENCE();
    return bad;
}

#define VELOCITY_ARGS                                                                  \
    const double *restrict b, const double *restrict g, const double *restrict z,      \
        double *restrict T, double *restrict G, double *restrict J, double *restrict Ga, \
        double *restrict Ja, double *restrict theta, double *restrict joint,           \
        double *restrict reach, Py_ssize_t n, double l, double e1, double e2,          \
        const double s[4]

CLONES
static Py_ssize_t velocity_loop(VELOCITY_ARGS)
{
    return velocity_body(b, g, z, T, G, J, Ga, Ja, theta, joint, reach, n, l, e1, e2, s, 1);
}

CLONES
static Py_ssize_t velocity_loop_no_angles(VELOCITY_ARGS)
{
    return velocity_body(b, g, z, T, G, J, Ga, Ja, theta, joint, reach, n, l, e1, e2, s, 0);
}

static Py_ssize_t velocity_poses(void *const *p, Py_ssize_t n, const double d[3],
                                 const double *s)
{
    if (!p[8] && !p[9])  /* neither theta nor joint asked for */
        return velocity_loop_no_angles(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8],
                                       p[9], p[10], n, d[0], d[1], d[2], s);
    return velocity_loop(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10], n,
                         d[0], d[1], d[2], s);
}

static PyObject *py_velocity(PyObject *self, PyObject *args)
{
    static const Py_ssize_t per_pose[11] = {1, 1, 1, 4, 12, 12, 12, 12, 4, 4, 4};
    (void)self;
    return call_pose_loop(args, 11, per_pose, NULL, 3, 0x7F8u, 1, "velocity", velocity_poses);
}

/* ------------------------------------------------------------------------- */
/* Forward-singularity measures (§5): singular values of G_n, J_n              */
/* ------------------------------------------------------------------------- */

/* Largest and smallest eigenvalue of a symmetric 3x3 matrix (trigonometric solution of
   the characteristic cubic, as singularity._eigenvalues_from_entries). */
static inline ALWAYS void eig3(double a00, double a01, double a02, double a11, double a12,
                               double a22, double *l1, double *l2, double *l3)
{
    /* a Gram matrix whose trace is below 1e-100 or above 1e100 is scaled by it first (p^3
       would underflow or overflow); the others are computed unscaled (x * 1.0 = x) */
    double big = fabs(a00) + fabs(a11) + fabs(a22);
    double sc = ((big < 1e-100) | (big > 1e100)) & (big > 0.0) & (big < HUGE_VAL) ? big : 1.0;
    double inv = 1.0 / sc;
    a00 *= inv; a01 *= inv; a02 *= inv; a11 *= inv; a12 *= inv; a22 *= inv;
    double q = (a00 + a11 + a22) / 3.0;
    double p1 = a01 * a01 + a02 * a02 + a12 * a12;
    double b00 = a00 - q, b11 = a11 - q, b22 = a22 - q;
    double p = sqrt((b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * p1) / 6.0);
    double safe = p > 0 ? p : 1.0;
    double det = (b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02)
                  + a02 * (a01 * a12 - b11 * a02));
    double r = pclip(det / (2.0 * (safe * safe * safe)), -1.0, 1.0);
    double phi = acos(r) / 3.0;
    *l1 = (q + 2.0 * p * cos(phi)) * sc;
    *l3 = (q + 2.0 * p * cos(phi + 2.0 * PI / 3.0)) * sc;
    *l2 = 3.0 * q * sc - *l1 - *l3;
}

/* One branch's rows of G_paper, G_actuated, J_paper, J_actuated (scaled as
   singularity.normalised_matrices) added to the four Gram matrices g0..g3 (6 entries each:
   00, 01, 02, 11, 12, 22). Written as a macro of scalars so that GCC keeps everything in
   registers and vectorizes the pose loop. */
#define GRAM_ADD(g, a, b, c) \
    g[0] += (a) * (a); g[1] += (a) * (b); g[2] += (a) * (c); \
    g[3] += (b) * (b); g[4] += (b) * (c); g[5] += (c) * (c);

#define MEASURE_BRANCH(i)                                                               \
    {                                                                                   \
        double h = c.h[i], v = c.v[i];                                                  \
        double r2_ = h * h + v * v, r = sqrt(r2_);   /* np.hypot, to within 1 ulp */    \
        reach = r > reach ? r : reach;                                                  \
        bad |= out_of_reach(four_l2, r2_);                                              \
        double q = sqrt(pos(four_l2 - r * r));                                          \
        double k = s[i] * q / r;                                                        \
        double ph = 0.5 * (h - k * v), pv = 0.5 * (v + k * h);                          \
        double t = BRANCH_SIGN[i] * s[i] * r * q / 2.0;                                 \
        double inv_t = 1.0 / t, inv_ta = BRANCH_SIGN[i] * inv_t;                        \
        double a0 = (ph * c.dh[i][0] + pv * c.dv[i][0]) * sc01;                         \
        double a1 = (ph * c.dh[i][1] + pv * c.dv[i][1]) * sc01;                         \
        double a2 = (ph * c.dh[i][2] + pv * c.dv[i][2]) * sc2;                          \
        double b0 = (h * c.dh[i][0] + v * c.dv[i][0]) * sc01;                           \
        double b1 = (h * c.dh[i][1] + v * c.dv[i][1]) * sc01;                           \
        double b2 = (h * c.dh[i][2] + v * c.dv[i][2]) * sc2;                            \
        double fj = l * l * inv_t, fa = l * l * inv_ta;                                 \
        GRAM_ADD(g0, a0, a1, a2)                                                        \
        GRAM_ADD(g1, b0, b1, b2)                                                        \
        GRAM_ADD(g2, a0 * fj, a1 * fj, a2 * fj)                                         \
        GRAM_ADD(g3, b0 * fa, b1 * fa, b2 * fa)                                         \
    }

/* The four measures at one pose (as singularity._slab): sig[3m + 0, 1, 2] are the
   singular values (largest first) of G_paper, G_actuated, J_paper, J_actuated; r the
   largest r_i (unnormalised); bad: some branch out of reach (NaN measures). */
typedef struct { double sig[12]; double r; int bad; } Measures;

#define MEASURE_EIG(m, g)                                                              \
    {                                                                                  \
        double l1, l2, l3;                                                             \
        eig3(g[0], g[1], g[2], g[3], g[4], g[5], &l1, &l2, &l3);                       \
        out.sig[3 * (m)] = sqrt(pos(l1)) * nan_if;                                     \
        out.sig[3 * (m) + 1] = sqrt(pos(l2)) * nan_if;                                 \
        out.sig[3 * (m) + 2] = sqrt(pos(l3)) * nan_if;                                 \
    }

static inline ALWAYS Measures measures_pose(double cb, double sb, double cg, double sg,
                                            double z, double l, double e1, double e2,
                                            double s0, double s1, double s2, double s3)
{
    Chords c;
    chords(cb, sb, cg, sg, z, e1, e2, &c);
    const double s[4] = {s0, s1, s2, s3};
    const double sc01 = 1.0 / (l * l), sc2 = 1.0 / l, four_l2 = 4.0 * l * l;
    double g0[6] = {0, 0, 0, 0, 0, 0}, g1[6] = {0, 0, 0, 0, 0, 0};
    double g2[6] = {0, 0, 0, 0, 0, 0}, g3[6] = {0, 0, 0, 0, 0, 0};
    double reach = 0.0;
    int bad = 0;
    MEASURE_BRANCH(0)
    MEASURE_BRANCH(1)
    MEASURE_BRANCH(2)
    MEASURE_BRANCH(3)
    double nan_if = bad ? NAN : 1.0;
    Measures out;
    MEASURE_EIG(0, g0)
    MEASURE_EIG(1, g1)
    MEASURE_EIG(2, g2)
    MEASURE_EIG(3, g3)
    out.r = reach;
    out.bad = bad;
    return out;
}

/* Grid rows [b0, b1) of a (nb, ng, nz) grid; outputs are (nb, ng, nz) C-ordered arrays,
   o[2m], o[2m + 1]: sigma_min and sigma_max of measure m. */
CLONES
static void singularity_grid_loop(const double *cbv, const double *sbv, const double *cgv,
                                  const double *sgv, const double *restrict zv, Py_ssize_t b0,
                                  Py_ssize_t b1, Py_ssize_t ng, Py_ssize_t nz,
                                  double *const sig[8], double *restrict reach,
                                  uint8_t *restrict reachable, double l, double e1, double e2,
                                  const double s[4])
{
    const double two_l = 2.0 * l, s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
    double *restrict o0 = sig[0], *restrict o1 = sig[1], *restrict o2 = sig[2],
           *restrict o3 = sig[3], *restrict o4 = sig[4], *restrict o5 = sig[5],
           *restrict o6 = sig[6], *restrict o7 = sig[7];
    for (Py_ssize_t ib = b0; ib < b1; ib++) {
        for (Py_ssize_t ig = 0; ig < ng; ig++) {
            const double cb = cbv[ib], sb = sbv[ib], cg = cgv[ig], sg = sgv[ig];
            const Py_ssize_t base = (ib * ng + ig) * nz;
            double *restrict p0 = o0 + base, *restrict p1 = o1 + base, *restrict p2 = o2 + base,
                   *restrict p3 = o3 + base, *restrict p4 = o4 + base, *restrict p5 = o5 + base,
                   *restrict p6 = o6 + base, *restrict p7 = o7 + base;
            double *restrict pr = reach + base;
            uint8_t *restrict pok = reachable + base;
#pragma omp simd
            for (Py_ssize_t iz = 0; iz < nz; iz++) {
                Measures m = measures_pose(cb, sb, cg, sg, zv[iz], l, e1, e2, s0, s1, s2, s3);
                p0[iz] = m.sig[2]; p1[iz] = m.sig[0]; p2[iz] = m.sig[5]; p3[iz] = m.sig[3];
                p4[iz] = m.sig[8]; p5[iz] = m.sig[6]; p6[iz] = m.sig[11]; p7[iz] = m.sig[9];
                pr[iz] = m.r / two_l;
                pok[iz] = !m.bad;
            }
        }
    }
}

CLONES
static Py_ssize_t singularity_pose_loop(const double *restrict cb, const double *restrict sb,
                                        const double *restrict cg, const double *restrict sg,
                                        const double *restrict z, Py_ssize_t n,
                                        double *restrict sig, double *restrict reach,
                                        uint8_t *restrict reachable, double l, double e1,
                                        double e2, const double s[4])
{
    const double two_l = 2.0 * l, s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
    Py_ssize_t bad = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        Measures m = measures_pose(cb[i], sb[i], cg[i], sg[i], z[i], l, e1, e2, s0, s1, s2, s3);
        for (int k = 0; k < 12; k++) sig[12 * i + k] = m.sig[k];
        reach[i] = m.r / two_l;
        reachable[i] = !m.bad;
        bad += m.bad;
    }
    return bad;
}

static PyObject *py_singularity_grid(PyObject *self, PyObject *args)
{
    PyObject *o[15];
    Py_ssize_t b0, b1;
    double l, e1, e2, s[4];
    (void)self;
    if (!unpack(args, 15, o, "nnddd(dddd)", &b0, &b1, &l, &e1, &e2, &s[0], &s[1], &s[2],
                &s[3]))
        return NULL;
    Py_ssize_t nb = length_of(o[0]), ng = length_of(o[2]), nz = length_of(o[4]);
    if (nb < 0 || ng < 0 || nz < 0) return NULL;
    if (b0 < 0 || b1 > nb || b0 > b1) {
        PyErr_SetString(PyExc_ValueError, "singularity_grid: bad row range");
        return NULL;
    }
    Buf b[15];
    Py_ssize_t total = nb * ng * nz;
    Py_ssize_t sizes[15] = {nb, nb, ng, ng, nz, total, total, total, total, total, total,
                            total, total, total, total};
    Py_ssize_t items[15] = {8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 1};
    int ok = get_buffers(o, b, 15, sizes, items, 5, 0u, "singularity_grid");
    if (ok) {
        double *sig[8];
        for (int m = 0; m < 8; m++) sig[m] = DPTR(b[5 + m]);
        Py_BEGIN_ALLOW_THREADS
        singularity_grid_loop(DPTR(b[0]), DPTR(b[1]), DPTR(b[2]), DPTR(b[3]), DPTR(b[4]), b0, b1,
                              ng, nz, sig, DPTR(b[13]), (uint8_t *)b[14].view.buf, l, e1, e2, s);
        Py_END_ALLOW_THREADS
    }
    release(b, 15);
    if (!ok) return NULL;
    Py_RETURN_NONE;
}

static Py_ssize_t measures_at_poses(void *const *p, Py_ssize_t n, const double d[3],
                                    const double *s)
{
    return singularity_pose_loop(p[0], p[1], p[2], p[3], p[4], n, p[5], p[6], p[7], d[0], d[1],
                                 d[2], s);
}

static PyObject *py_singularity_poses(PyObject *self, PyObject *args)
{
    static const Py_ssize_t per_pose[8] = {1, 1, 1, 1, 1, 12, 1, 1};
    static const Py_ssize_t items[8] = {8, 8, 8, 8, 8, 8, 8, 1};
    (void)self;
    return call_pose_loop(args, 8, per_pose, items, 5, 0u, 1, "singularity_poses",
                          measures_at_poses);
}

/* ------------------------------------------------------------------------- */
/* Workspace search (§6): reach, regularity margin, largest joint angles      */
/* ------------------------------------------------------------------------- */

/* The copy of urr2rru.workspace.search._search_block, fused per pose. The same operations
   in the same order (the chords of geometry.chord_components, the elbow-out links of
   geometry.branch_links over l, the minima of the five readings), compiled without
   floating-point contraction: no fused multiply-add, so that the cosines are those numpy
   computes bit for bit (an FMA changes a cosine near 1 by an ulp, its arccos by ~1e-8).
   The minima propagate NaN as numpy's minimum; the margin test is numpy's
   (r <= hi) & (r >= lo) & (r > 0), or geometry.within_reach when use_reach. */
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off")

#define WS_READINGS 5   /* workspace.conditions.READINGS: base, platform, ends, middle, ujoint */
#define WS_CHUNK 256
/* numpy's minimum (NaN if either is), as two selects (a || or | of the comparisons kept
   the pose loop scalar) */
#define WS_MIN(a, b) ((a) != (a) ? (a) : ((a) < (b) ? (a) : (b)))

#define WS_BRANCH(i, H, V)                                                              \
    {                                                                                   \
        double h = (H), v = (V), r2 = h * h + v * v, r = sqrt(r2);                      \
        double k2 = four_l2 / r2 - 1.0;                                                 \
        double in_reach = ((k2 >= K2_LIMIT) & (k2 < HUGE_VAL)) ? 1.0 : NAN;            \
        double in_margin = ((r <= hi) & (r >= lo) & (r > 0.0)) ? 1.0 : NAN;            \
        flag *= use_reach ? in_reach : in_margin;                                       \
        k2 = ((k2 < 0.0) & (k2 >= K2_LIMIT)) ? 0.0 : k2;                                \
        double k = sqrt(k2);                                                            \
        double ph = 0.5 * (h - k * v), pv = 0.5 * (v + k * h);                          \
        sp[i] = pv * inv_l;                                                             \
        sd[i] = (v - pv) * inv_l;                                                       \
        cd[i] = (h - ph) * inv_l;                                                       \
        double c = r * half_inv_l;                                                      \
        cmin = (i) == 0 ? c : WS_MIN(cmin, c);                                          \
    }

/* One pose: returns 1 where regular, NaN where not (a double, not an int: a conversion
   of the comparisons to int kept the loop from vectorizing), and writes the smallest
   cosine of the five readings to c0..c4 (scalars: an array did the same) */
static inline ALWAYS double workspace_pose(double cb, double sb, double cg, double sg, double z,
                                        double l, double e1, double e2, double lo, double hi,
                                        int use_reach, double *c0, double *c1, double *c2,
                                        double *c3, double *c4)
{
    const double inv_l = 1.0 / l, half_inv_l = 0.5 * inv_l, two_l = 2.0 * l;
    const double four_l2 = two_l * two_l;
    double w = z / cb, x0 = w * sb, h12 = e2 - e1 * cg, h34 = e2 - e1 * cb;
    double es = e1 * sg, esb = e1 * sb;
    double sp[4], sd[4], cd[4], cmin = 0.0;
    double flag = 1.0;
    WS_BRANCH(0, h12, w - es)
    WS_BRANCH(1, h12, w + es)
    WS_BRANCH(2, h34 + x0, z + esb)
    WS_BRANCH(3, h34 - x0, z - esb)
    double base = WS_MIN(WS_MIN(sp[0], sp[1]) * cb, WS_MIN(sp[2], sp[3]));
    double s3 = sd[2] * cb + cd[2] * sb;  /* sin(psi_d3 + beta) */
    double s4 = sd[3] * cb - cd[3] * sb;  /* sin(psi_d4 - beta) */
    double s34 = WS_MIN(s3, s4);
    double plat = WS_MIN(WS_MIN(sd[0] * cg - cd[0] * sg, sd[1] * cg + cd[1] * sg), cg * s34);
    *c0 = base;
    *c1 = plat;
    *c2 = WS_MIN(base, plat);
    *c3 = cmin;
    *c4 = WS_MIN(WS_MIN(WS_MIN(cb, cg), WS_MIN(sp[0], sp[1])), s34);
    return flag;
}

/* The largest joint angle of a reading from its smallest cosine c (search._search:
   arccos(clip(c, -1, 1)), doubled for "middle": scale 2, else 1, exact) */
#define WS_ANGLE(c, scale) (acos((c) > 1.0 ? 1.0 : ((c) < -1.0 ? -1.0 : (c))) * (scale))
#define WS_SCALE(k) ((k) == 3 ? 2.0 : 1.0)

#define WS_POSE_LOOP(reach_only)                                                        \
    {                                                                                   \
        _Pragma("omp simd")                                                             \
        for (Py_ssize_t j = 0; j < m; j++)                                              \
            nan_if[j] = workspace_pose(cb, sb, cg, sg, zv[s + j], l, e1, e2, lo, hi,    \
                                       reach_only, &cos_min[0][j], &cos_min[1][j],      \
                                       &cos_min[2][j], &cos_min[3][j], &cos_min[4][j]); \
    }

/* Grid rows [b0, b1) of a (nb, ng, nz) grid: regular (uint8) and, for every reading k with
   out[k] not NULL, the largest angle as float32, NaN where not regular. */
CLONES
static void workspace_grid_loop(const double *cbv, const double *sbv, const double *cgv,
                                const double *sgv, const double *restrict zv, Py_ssize_t b0,
                                Py_ssize_t b1, Py_ssize_t ng, Py_ssize_t nz,
                                uint8_t *restrict regular, float *const out[WS_READINGS],
                                double l, double e1, double e2, double lo, double hi,
                                int use_reach)
{
    double cos_min[WS_READINGS][WS_CHUNK], nan_if[WS_CHUNK];  /* 1 regular, NaN not */
    for (Py_ssize_t ib = b0; ib < b1; ib++) {
        for (Py_ssize_t ig = 0; ig < ng; ig++) {
            const double cb = cbv[ib], sb = sbv[ib], cg = cgv[ig], sg = sgv[ig];
            const Py_ssize_t row = (ib * ng + ig) * nz;
            for (Py_ssize_t s = 0; s < nz; s += WS_CHUNK) {
                const Py_ssize_t m = nz - s < WS_CHUNK ? nz - s : WS_CHUNK;
                /* use_reach a constant in each loop: a select on it kept them scalar */
                if (use_reach) WS_POSE_LOOP(1) else WS_POSE_LOOP(0)
                uint8_t *restrict reg = regular + row + s;
                for (Py_ssize_t j = 0; j < m; j++) reg[j] = nan_if[j] == 1.0;
                for (int k = 0; k < WS_READINGS; k++) {
                    if (out[k] == NULL) continue;
                    float *restrict o = out[k] + row + s;
                    const double *restrict c = cos_min[k];
                    const double scale = WS_SCALE(k);
#pragma omp simd
                    for (Py_ssize_t j = 0; j < m; j++)  /* a uint8 mask here: not vectorized */
                        o[j] = (float)(WS_ANGLE(c[j], scale) * nan_if[j]);
                }
            }
        }
    }
}

/* n poses: ok (uint8) and the five largest angles (n*5 float64, READINGS order), not
   masked (the parity test's view of the per-pose values) */
CLONES
static void workspace_pose_loop(const double *restrict cb, const double *restrict sb,
                                const double *restrict cg, const double *restrict sg,
                                const double *restrict z, Py_ssize_t n,
                                uint8_t *restrict okv, double *restrict ang, double l,
                                double e1, double e2, double lo, double hi, int use_reach)
{
    for (Py_ssize_t i = 0; i < n; i++) {
        double c[WS_READINGS];
        okv[i] = 1.0 == workspace_pose(cb[i], sb[i], cg[i], sg[i], z[i], l, e1, e2, lo, hi,
                                         use_reach, &c[0], &c[1], &c[2], &c[3], &c[4]);
        for (int k = 0; k < WS_READINGS; k++)
            ang[WS_READINGS * i + k] = WS_ANGLE(c[k], WS_SCALE(k));
    }
}

#pragma GCC pop_options

static PyObject *py_workspace_grid(PyObject *self, PyObject *args)
{
    enum { COUNT = 6 + WS_READINGS };
    PyObject *o[COUNT];
    Py_ssize_t b0, b1;
    double l, e1, e2, lo, hi;
    int use_reach;
    (void)self;
    if (!unpack(args, COUNT, o, "nndddddp", &b0, &b1, &l, &e1, &e2, &lo, &hi, &use_reach))
        return NULL;
    Py_ssize_t nb = length_of(o[0]), ng = length_of(o[2]), nz = length_of(o[4]);
    if (nb < 0 || ng < 0 || nz < 0) return NULL;
    if (b0 < 0 || b1 > nb || b0 > b1) {
        PyErr_SetString(PyExc_ValueError, "workspace_grid: bad row range");
        return NULL;
    }
    Buf b[COUNT];
    Py_ssize_t total = nb * ng * nz;
    Py_ssize_t sizes[COUNT] = {nb, nb, ng, ng, nz, total, total, total, total, total, total};
    Py_ssize_t items[COUNT] = {8, 8, 8, 8, 8, 1, 4, 4, 4, 4, 4};
    int ok = get_buffers(o, b, COUNT, sizes, items, 5, 0x7c0u, "workspace_grid");
    if (ok) {
        float *out[WS_READINGS];
        for (int k = 0; k < WS_READINGS; k++)
            out[k] = b[6 + k].held ? (float *)b[6 + k].view.buf : NULL;
        Py_BEGIN_ALLOW_THREADS
        workspace_grid_loop(DPTR(b[0]), DPTR(b[1]), DPTR(b[2]), DPTR(b[3]), DPTR(b[4]), b0, b1,
                            ng, nz, (uint8_t *)b[5].view.buf, out, l, e1, e2, lo, hi,
                            use_reach);
        Py_END_ALLOW_THREADS
    }
    release(b, COUNT);
    if (!ok) return NULL;
    Py_RETURN_NONE;
}

static PyObject *py_workspace_poses(PyObject *self, PyObject *args)
{
    PyObject *o[7];
    double l, e1, e2, lo, hi;
    int use_reach;
    (void)self;
    if (!unpack(args, 7, o, "dddddp", &l, &e1, &e2, &lo, &hi, &use_reach)) return NULL;
    Py_ssize_t n = length_of(o[0]);
    if (n < 0) return NULL;
    Buf b[7];
    Py_ssize_t sizes[7] = {n, n, n, n, n, n, WS_READINGS * n};
    Py_ssize_t items[7] = {8, 8, 8, 8, 8, 1, 8};
    int ok = get_buffers(o, b, 7, sizes, items, 5, 0u, "workspace_poses");
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        workspace_pose_loop(DPTR(b[0]), DPTR(b[1]), DPTR(b[2]), DPTR(b[3]), DPTR(b[4]), n,
                            (uint8_t *)b[5].view.buf, DPTR(b[6]), l, e1, e2, lo, hi,
                            use_reach);
        Py_END_ALLOW_THREADS
    }
    release(b, 7);
    if (!ok) return NULL;
    Py_RETURN_NONE;
}

/* ------------------------------------------------------------------------- */
/* Forward kinematics (§3.2)                                                  */
/* ------------------------------------------------------------------------- */

/* numpy's wrap pi - mod(pi - x, 2 pi) with numpy's floor-mod */
static double wrap(double x)
{
    double y = PI - x, m = fmod(y, TWO_PI);
    if (m != 0.0 && m < 0.0) m += TWO_PI;
    if (m == 0.0) m = 0.0;
    return PI - m;
}

typedef struct { double p0, ps, pc, q0, qs, qc; } BranchEq;

/* position.branch_equation_coefficients */
static void branch_eq(double psi, int i, double l, double e1, double e2, BranchEq *c)
{
    double cp = cos(psi), sp = sin(psi);
    c->q0 = e1 * e1 + e2 * e2 - 2 * l * e2 * cp;
    c->qc = -2 * e1 * e2 + 2 * l * e1 * cp;
    switch (i) {
    case 0: c->p0 = -2 * l * sp; c->ps = -2 * e1; c->pc = 0.0; c->qs = 2 * l * e1 * sp; break;
    case 1: c->p0 = -2 * l * sp; c->ps = 2 * e1; c->pc = 0.0; c->qs = -2 * l * e1 * sp; break;
    case 2: c->p0 = 0.0; c->ps = 2 * e2 - 2 * l * cp; c->pc = -2 * l * sp;
            c->qs = -2 * l * e1 * sp; break;
    default: c->p0 = 0.0; c->ps = -(2 * e2 - 2 * l * cp); c->pc = -2 * l * sp;
             c->qs = 2 * l * e1 * sp; break;
    }
}

/* position.pair_resultant_polynomial: (1 + t^2)^3 Res_w, low order first, 7 coefficients */
static void pair_sextic(const BranchEq *a, const BranchEq *b, double out[7])
{
    double P1[3] = {a->p0 + a->pc, 2 * a->ps, a->p0 - a->pc};
    double Q1[3] = {a->q0 + a->qc, 2 * a->qs, a->q0 - a->qc};
    double P2[3] = {b->p0 + b->pc, 2 * b->ps, b->p0 - b->pc};
    double Q2[3] = {b->q0 + b->qc, 2 * b->qs, b->q0 - b->qc};
    double dq[3], dp[3], dq2[5] = {0}, cr[5] = {0};
    for (int k = 0; k < 3; k++) { dq[k] = Q1[k] - Q2[k]; dp[k] = P1[k] - P2[k]; }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            dq2[i + j] += dq[i] * dq[j];
            cr[i + j] += P1[i] * Q2[j] - P2[i] * Q1[j];
        }
    for (int k = 0; k < 7; k++) out[k] = 0.0;
    for (int k = 0; k < 5; k++) { out[k] += dq2[k]; out[k + 2] += dq2[k]; }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 5; j++) out[i + j] += dp[i] * cr[j];
}

static void to_psi(const double theta[4], double psi[4])
{
    psi[0] = theta[0]; psi[1] = PI - theta[1]; psi[2] = theta[2]; psi[3] = theta[3];
}

static Py_ssize_t sextics_of_sets(void *const *p, Py_ssize_t n, const double d[3],
                                  const double *s)
{
    const double *th = p[0];
    double *out = p[1];
    (void)s;
    for (Py_ssize_t k = 0; k < n; k++) {
        double psi[4];
        BranchEq c[4];
        to_psi(th + 4 * k, psi);
        for (int i = 0; i < 4; i++) branch_eq(psi[i], i, d[0], d[1], d[2], &c[i]);
        pair_sextic(&c[0], &c[1], out + 14 * k);
        pair_sextic(&c[2], &c[3], out + 14 * k + 7);
    }
    return 0;
}

static PyObject *py_fk_sextics(PyObject *self, PyObject *args)
{
    static const Py_ssize_t per_set[2] = {4, 14};
    (void)self;
    PyObject *r = call_pose_loop(args, 2, per_set, NULL, 1, 0u, 0, "fk_sextics",
                                 sextics_of_sets);
    if (r == NULL) return NULL;
    Py_DECREF(r);
    Py_RETURN_NONE;
}

/* --- loop equations in x = (beta, gamma, w), w = z0 sec(beta) --- */

typedef struct {
    double l, e1, e2;
    double cpsi[4], spsi[4];
} FKParams;

/* f_r = F_i / (2l)^2 of the branches used[r], their gradients in (beta, gamma, w)
   (J may be NULL) and the relative chord lengths rho_r = r_i / 2l (rho may be NULL);
   returns sum f_r^2. The chords are those of geometry.branch_chords
   with z0 = w cos(beta). */
static double loop_equations(const FKParams *P, const double x[3], const int *used, int m,
                             double f[4], double J[4][3], double rho[4])
{
    double cb = cos(x[0]), sb = sin(x[0]), cg = cos(x[1]), sg = sin(x[1]), w = x[2];
    double e1 = P->e1, e2 = P->e2, l = P->l, scale = 1.0 / (4.0 * l * l), sum = 0.0;
    for (int r = 0; r < m; r++) {
        int i = used[r];
        double h, v, dh[3], dv[3];
        switch (i) {
        case 0: h = e2 - e1 * cg; v = w - e1 * sg;
                dh[0] = 0; dh[1] = e1 * sg; dh[2] = 0; dv[0] = 0; dv[1] = -e1 * cg; dv[2] = 1;
                break;
        case 1: h = e2 - e1 * cg; v = w + e1 * sg;
                dh[0] = 0; dh[1] = e1 * sg; dh[2] = 0; dv[0] = 0; dv[1] = e1 * cg; dv[2] = 1;
                break;
        case 2: h = e2 - e1 * cb + w * sb; v = w * cb + e1 * sb;
                dh[0] = e1 * sb + w * cb; dh[1] = 0; dh[2] = sb;
                dv[0] = -w * sb + e1 * cb; dv[1] = 0; dv[2] = cb; break;
        default: h = e2 - e1 * cb - w * sb; v = w * cb - e1 * sb;
                 dh[0] = e1 * sb - w * cb; dh[1] = 0; dh[2] = -sb;
                 dv[0] = -w * sb - e1 * cb; dv[1] = 0; dv[2] = cb; break;
        }
        f[r] = (h * h + v * v - 2 * l * (h * P->cpsi[i] + v * P->spsi[i])) * scale;
        sum += f[r] * f[r];
        if (rho) rho[r] = hypot(h, v) / (2 * l);
        if (J) {
            double a = (2 * h - 2 * l * P->cpsi[i]) * scale;
            double b = (2 * v - 2 * l * P->spsi[i]) * scale;
            for (int k = 0; k < 3; k++) J[r][k] = a * dh[k] + b * dv[k];
        }
    }
    return sum;
}

/* One-sided Jacobi SVD of an m x 3 matrix (m = 3 or 4): on return A holds U Sigma (its
   columns, orthogonal), V the right singular vectors, sigma the column norms. */
static void jacobi3(double A[4][3], int m, double V[3][3], double sigma[3])
{
    for (int r = 0; r < 3; r++)
        for (int k = 0; k < 3; k++) V[r][k] = r == k;
    for (int sweep = 0; sweep < 30; sweep++) {
        int rotated = 0;
        for (int p = 0; p < 2; p++)
            for (int q = p + 1; q < 3; q++) {
                double alpha = 0, beta = 0, gamma = 0;
                for (int r = 0; r < m; r++) {
                    alpha += A[r][p] * A[r][p];
                    beta += A[r][q] * A[r][q];
                    gamma += A[r][p] * A[r][q];
                }
                if (gamma == 0.0 || fabs(gamma) <= 1e-15 * sqrt(alpha * beta)) continue;
                rotated = 1;
                double zeta = (beta - alpha) / (2 * gamma);
                double t = (zeta >= 0 ? 1.0 : -1.0) / (fabs(zeta) + sqrt(1 + zeta * zeta));
                double c = 1 / sqrt(1 + t * t), s = c * t;
                for (int r = 0; r < m; r++) {
                    double ap = A[r][p], aq = A[r][q];
                    A[r][p] = c * ap - s * aq;
                    A[r][q] = s * ap + c * aq;
                }
                for (int r = 0; r < 3; r++) {
                    double vp = V[r][p], vq = V[r][q];
                    V[r][p] = c * vp - s * vq;
                    V[r][q] = s * vp + c * vq;
                }
            }
        if (!rotated) break;
    }
    for (int k = 0; k < 3; k++) {
        double s2 = 0;
        for (int r = 0; r < m; r++) s2 += A[r][k] * A[r][k];
        sigma[k] = sqrt(s2);
    }
}

/* The smallest singular value of an m x 3 matrix (numpy.linalg.svd(...)[-1]) */
static double sigma_min3(const double M[4][3], int m)
{
    double A[4][3], V[3][3], sigma[3];
    for (int r = 0; r < m; r++)
        for (int k = 0; k < 3; k++) A[r][k] = M[r][k];
    jacobi3(A, m, V, sigma);
    double s = sigma[0] < sigma[1] ? sigma[0] : sigma[1];
    return s < sigma[2] ? s : sigma[2];
}

/* Least squares min |J x - b| (J m x 3, m = 3 or 4) by the SVD above, singular values
   below eps * max(m, 3) * sigma_max dropped (numpy.linalg.lstsq's default). */
static void lstsq3_svd(const double J[4][3], const double *rhs, int m, double x[3])
{
    double A[4][3], V[3][3], sigma[3];
    for (int r = 0; r < m; r++)
        for (int k = 0; k < 3; k++) A[r][k] = J[r][k];
    jacobi3(A, m, V, sigma);
    double smax = 0.0;
    for (int k = 0; k < 3; k++) smax = sigma[k] > smax ? sigma[k] : smax;
    double cut = 2.220446049250313e-16 * (m > 3 ? m : 3) * smax;
    x[0] = x[1] = x[2] = 0.0;
    for (int k = 0; k < 3; k++) {
        if (!(sigma[k] > cut)) continue;
        double ub = 0;
        for (int r = 0; r < m; r++) ub += A[r][k] * rhs[r];
        double coef = ub / (sigma[k] * sigma[k]);   /* (u_k . b) / sigma_k, u_k = A_k / sigma_k */
        for (int r = 0; r < 3; r++) x[r] += coef * V[r][k];
    }
}

/* Least squares min |J x - b| as numpy.linalg.lstsq. The fast path solves the normal
   equations J^T J x = J^T b by Cramer's rule when they are well conditioned (det above
   1e-10 of the product of the diagonal: cond(J) below about 1e5, where the squared
   condition costs at most 1e-6 of the Gauss-Newton step, which the next iteration
   corrects); else the SVD above (the minimum-norm solution with lstsq's cut-off). */
static void lstsq3(const double J[4][3], const double *rhs, int m, double x[3])
{
    double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0, c0 = 0, c1 = 0, c2 = 0;
    for (int r = 0; r < m; r++) {
        const double *j = J[r];
        a00 += j[0] * j[0]; a01 += j[0] * j[1]; a02 += j[0] * j[2];
        a11 += j[1] * j[1]; a12 += j[1] * j[2]; a22 += j[2] * j[2];
        c0 += j[0] * rhs[r]; c1 += j[1] * rhs[r]; c2 += j[2] * rhs[r];
    }
    double m00 = a11 * a22 - a12 * a12, m01 = a02 * a12 - a01 * a22, m02 = a01 * a12 - a02 * a11;
    double det = a00 * m00 + a01 * m01 + a02 * m02;
    if (!(det > 1e-10 * a00 * a11 * a22)) { lstsq3_svd(J, rhs, m, x); return; }
    double m11 = a00 * a22 - a02 * a02, m12 = a01 * a02 - a00 * a12, m22 = a00 * a11 - a01 * a01;
    x[0] = (m00 * c0 + m01 * c1 + m02 * c2) / det;
    x[1] = (m01 * c0 + m11 * c1 + m12 * c2) / det;
    x[2] = (m02 * c0 + m12 * c1 + m22 * c2) / det;
}

/* forward._FOLD_SCALE and refine.SLOPE_FLOOR, MINIMAX_ITERATIONS, PROVEN_UNMET */
#define FOLD_SCALE 0.1
#define SLOPE_FLOOR 1e-12
#define MINIMAX_ITERATIONS 4
#define PROVEN_UNMET 1.5

/* As forward._polish: Gauss-Newton on the loop equations of `used`, 8 iterations at
   most, stopping when max |f| < 1e-15, when a step is not finite or raises |f|, or after
   a step below 1e-15 relative (round-off). Leaves the loop residuals at the result in f
   and returns their largest magnitude. */
static double polish(const FKParams *P, double x[3], const int *used, int m, double f[4])
{
    double J[4][3];
    double norm2 = loop_equations(P, x, used, m, f, J, NULL);
    for (int it = 0; it < 8; it++) {
        double mx = 0.0, rhs[4];
        for (int r = 0; r < m; r++) {
            mx = fabs(f[r]) > mx ? fabs(f[r]) : mx;
            rhs[r] = -f[r];
        }
        if (mx < 1e-15) return mx;
        double step[3], xn[3], Jn[4][3], fn[4];
        lstsq3(J, rhs, m, step);
        for (int k = 0; k < 3; k++) xn[k] = x[k] + step[k];
        if (!(isfinite(xn[0]) && isfinite(xn[1]) && isfinite(xn[2]))) break;
        double norm2n = loop_equations(P, xn, used, m, fn, Jn, NULL);
        if (sqrt(norm2n) > sqrt(norm2)) break;
        int tiny = 1;
        for (int k = 0; k < 3; k++) {
            tiny &= fabs(step[k]) <= 1e-15 * (fabs(x[k]) > 1.0 ? fabs(x[k]) : 1.0);
            x[k] = xn[k];
        }
        norm2 = norm2n;
        memcpy(f, fn, 4 * sizeof(double));
        memcpy(J, Jn, sizeof J);
        if (tiny) break;
    }
    double mx = 0.0;
    for (int r = 0; r < m; r++) mx = fabs(f[r]) > mx ? fabs(f[r]) : mx;
    return mx;
}

static double det3(const double a[3], const double b[3], const double c[3])
{
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
         + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/* forward._minimax_step: the Chebyshev solution dx of the linear model e + A dx (4 x 3);
   returns the least achievable max |e + A dx| (INFINITY when A has no left null vector) */
static double minimax_step(const double e[4], const double A[4][3], double dx[3])
{
    double lam[4], norm1 = 0.0, c = 0.0;
    for (int r = 0; r < 4; r++) {
        const double *rows[3];
        for (int k = 0, n = 0; k < 4; k++) if (k != r) rows[n++] = A[k];
        lam[r] = (r % 2 ? -1.0 : 1.0) * det3(rows[0], rows[1], rows[2]);
        norm1 += fabs(lam[r]);
        c += lam[r] * e[r];
    }
    if (!(norm1 > 0.0 && isfinite(norm1))) return INFINITY;
    c /= norm1;
    double rhs[4];
    for (int r = 0; r < 4; r++)
        rhs[r] = (lam[r] > 0 ? c : lam[r] < 0 ? -c : 0.0) - e[r];
    lstsq3_svd(A, rhs, 4, dx);
    return fabs(c);
}

/* refine.refine_minimax, one iteration: a Chebyshev step on the first-order input
   errors f_r / s_r, s_r = (h sin psi - v cos psi) / 2l. Returns 0 when the iteration ends
   (no first order, or the linear model proves the test unmet), else 1 with x moved. */
static int minimax_iteration(const FKParams *P, double x[3], const int *used,
                             double precision)
{
    double f[4], J[4][3], e[4], A[4][3];
    loop_equations(P, x, used, 4, f, J, NULL);
    double cb = cos(x[0]), sb = sin(x[0]), cg = cos(x[1]), sg = sin(x[1]);
    Chords c;
    chords(cb, sb, cg, sg, x[2] * cb, P->e1, P->e2, &c);
    for (int r = 0; r < 4; r++) {
        int i = used[r];
        double s = (c.h[i] * P->spsi[i] - c.v[i] * P->cpsi[i]) / (2 * P->l);
        if (!(fabs(s) > SLOPE_FLOOR)) return 0;
        e[r] = f[r] / s;
        for (int k = 0; k < 3; k++) A[r][k] = J[r][k] / s;
    }
    double dx[3] = {0.0, 0.0, 0.0};
    double least = minimax_step(e, A, dx);
    if (!(least <= PROVEN_UNMET * precision)) return 0;
    if (!(isfinite(dx[0]) && isfinite(dx[1]) && isfinite(dx[2]))) return 0;
    for (int k = 0; k < 3; k++) x[k] += dx[k];
    return 1;
}

/* position.inverse_kinematics (on_unreachable="nan"), one branch, one mode */
static double ik_theta(double h, double v, double l, int branch, double sign)
{
    double r = hypot(h, v), ratio = r / (2 * l);
    if (out_of_reach(4.0 * l * l, h * h + v * v)) return NAN;
    double phi = atan2(v, h), delta = acos(ratio > 1.0 ? 1.0 : ratio);
    double psi_d = phi - sign * delta;
    return wrap(branch == 1 ? PI - psi_d : psi_d);
}

typedef struct {
    double beta, gamma, z0, residual, closure, conditioning, predicted[2];
    double gn[4][3];   /* G_n = G diag(1, 1, l) / l^2 of the four branches (eq 29) */
    int8_t modes[4];
} Solution;

/* EXACT_LOOP_RESIDUAL and MERGE_EXACT of urr2rru.position.forward, SOLUTION_BOUND */
#define EXACT_LOOP_RESIDUAL 1e-13
#define MERGE_EXACT 1e-12
#define SOLUTION_BOUND 12

/* forward._certify: the solution at a polished candidate s->beta, s->gamma, s->z0 with
   loop residuals f = F / (2l)^2 (of the branches used), or 0 when some input used is
   reproduced neither within `precision` (inverse kinematics in its better mode) nor by
   its loop equation to round-off (F / (2 l r) <= EXACT_LOOP_RESIDUAL). Fills modes, residual, closure, predictions, G_n and the
   conditioning (sigma_min of the G_n rows used). */
static int certify(const FKParams *P, const double theta[4], const int *used, int m,
                   int dropped, double precision, const double f[4], Solution *s)
{
    double cb = cos(s->beta), sb = sin(s->beta), cg = cos(s->gamma), sg = sin(s->gamma);
    Chords c;
    chords(cb, sb, cg, sg, s->z0, P->e1, P->e2, &c);
    const double l = P->l, four_l2 = 4.0 * l * l;
    double res = 0.0, closure = 0.0;
    for (int i = 0; i < 4; i++) s->modes[i] = -1;
    for (int r = 0; r < m; r++) {
        int i = used[r];
        double e_out = fabs(wrap(ik_theta(c.h[i], c.v[i], l, i, 1.0) - theta[i]));
        double e_in = fabs(wrap(ik_theta(c.h[i], c.v[i], l, i, -1.0) - theta[i]));
        if (!isfinite(e_out)) e_out = INFINITY;
        if (!isfinite(e_in)) e_in = INFINITY;
        int best_in = e_in < e_out;
        s->modes[i] = (int8_t)best_in;
        double e = best_in ? e_in : e_out;
        /* the loop equation F_i / (2 l r_i) = r_i / 2l - cos(psi_i - phi_i) to round-off */
        double chord = hypot(c.h[i], c.v[i]), resolved = 2.0 * l * FOLD_SCALE;
        double loop = fabs(f[r]) * 2.0 * l / (chord > resolved ? chord : resolved);
        if (!(e <= precision || loop <= EXACT_LOOP_RESIDUAL)) return 0;
        res = e > res ? e : res;
        double eh = c.h[i] - l * P->cpsi[i], ev = c.v[i] - l * P->spsi[i];
        double gap = fabs(hypot(eh, ev) - l);
        closure = gap > closure ? gap : closure;
    }
    s->residual = res;
    s->closure = closure;
    s->predicted[0] = s->predicted[1] = NAN;
    if (dropped >= 0) {
        double a = ik_theta(c.h[dropped], c.v[dropped], l, dropped, 1.0);
        double b = ik_theta(c.h[dropped], c.v[dropped], l, dropped, -1.0);
        if (isfinite(a) && isfinite(b)) { s->predicted[0] = a; s->predicted[1] = b; }
    }
    /* G_i = p_i . dc_i/dx with the proximal link of geometry.branch_links ("out" for the
       dropped branch), scaled to G_n */
    double rows[4][3];
    for (int i = 0; i < 4; i++) {
        double h = c.h[i], v = c.v[i], r2 = h * h + v * v;
        double k2 = four_l2 / r2 - 1.0;
        if (k2 < 0.0 && k2 >= K2_LIMIT) k2 = 0.0;
        double k = (s->modes[i] == 1 ? -1.0 : 1.0) * sqrt(k2);
        double ph = 0.5 * (h - k * v), pv = 0.5 * (v + k * h);
        for (int j = 0; j < 3; j++)
            s->gn[i][j] = (ph * c.dh[i][j] + pv * c.dv[i][j]) / (j < 2 ? l * l : l);
    }
    for (int r = 0; r < m; r++)
        for (int j = 0; j < 3; j++) rows[r][j] = s->gn[used[r]][j];
    s->conditioning = sigma_min3(rows, m);
    return 1;
}

/* forward._same_solution: the inputs cannot tell a and b apart (|G_n dx| < merge at
   both, dx in (beta, gamma, z0 / l), |dx| < sqrt(merge)) */
static int same_solution(const Solution *a, const Solution *b, const int *used, int m,
                         double merge, double l)
{
    double dx[3] = {a->beta - b->beta, wrap(a->gamma - b->gamma), (a->z0 - b->z0) / l};
    double near = sqrt(merge);
    if (!(fabs(dx[0]) < near && fabs(dx[1]) < near && fabs(dx[2]) < near)) return 0;
    for (int r = 0; r < m; r++) {
        const double *ga = a->gn[used[r]], *gb = b->gn[used[r]];
        double da = ga[0] * dx[0] + ga[1] * dx[1] + ga[2] * dx[2];
        double db = gb[0] * dx[0] + gb[1] * dx[1] + gb[2] * dx[2];
        if (!(fabs(da) < merge && fabs(db) < merge)) return 0;
    }
    return 1;
}

/* forward._order: residual to 1e-12 rad, then height (highest first) */
static int before(const Solution *a, const Solution *b)
{
    double ka = floor(a->residual * 1e12 + 0.5), kb = floor(b->residual * 1e12 + 0.5);
    return ka < kb || (ka == kb && a->z0 > b->z0);
}

#define FK_MAX_CANDIDATES 128

typedef struct { double beta, gamma, w; } Candidate;

/* forward._route_candidates for one route: returns the number of candidates appended, -1
   for a continuum (the route's candidates are then dropped). */
static int route_candidates(const FKParams *P, const BranchEq eq[4], const double *phis,
                            int pair0, int third, Candidate *out, int room)
{
    const double scale = (2 * P->l) * (2 * P->l);
    const BranchEq *ca = &eq[pair0], *cb = &eq[pair0 + 1], *ct = &eq[third];
    int count = 0;
    for (int k = 0; k < 7; k++) {
        double phi = phis[k];
        if (phi != phi) continue;   /* NaN: no root in this slot */
        double sp = sin(phi), cp = cos(phi);
        double pa = ca->p0 + ca->ps * sp + ca->pc * cp, qa = ca->q0 + ca->qs * sp + ca->qc * cp;
        double pb = cb->p0 + cb->ps * sp + cb->pc * cp, qb = cb->q0 + cb->qs * sp + cb->qc * cp;
        double disc = pa * pa - 4 * qa;
        if (disc < -1e-9 * scale) continue;
        double sq = sqrt(disc > 0 ? disc : 0.0);
        double ws[2] = {(-pa + sq) / 2, (-pa - sq) / 2};
        int nw = ws[0] == ws[1] ? 1 : 2;
        for (int j = 0; j < nw; j++) {
            double w = ws[j];
            if (fabs(w * w + pb * w + qb) > 1e-6 * scale) continue;
            double A = ct->pc * w + ct->qc, B = ct->ps * w + ct->qs;
            double C = w * w + ct->p0 * w + ct->q0;
            double rho = hypot(A, B);
            if (rho <= 1e-12 * scale) {
                if (fabs(C) <= 1e-9 * scale) return -1;
                continue;
            }
            double ratio = -C / rho;
            if (fabs(ratio) > 1 + 1e-9) continue;
            double d = acos(pclip(ratio, -1.0, 1.0)), base = atan2(B, A);
            double xs[2] = {wrap(base + d), wrap(base - d)};
            for (int n = 0; n < 2; n++) {
                if (count >= room) return count;
                Candidate *c = &out[count++];
                if (pair0 == 0) { c->beta = xs[n]; c->gamma = phi; }
                else { c->beta = phi; c->gamma = xs[n]; }
                c->w = w;
            }
        }
    }
    return count;
}

/* forward._in_domain: |beta|, |gamma| < 90 deg, z0 = w cos(beta) >= Z0_MIN l */
#define Z0_MIN 1e-9
static int in_domain(const double x[3], double l)
{
    return fabs(x[0]) < PI / 2 && fabs(wrap(x[1])) < PI / 2 && x[2] * cos(x[0]) >= Z0_MIN * l;
}

/* The forward problem of one input set given the real roots phi of the two pair
   resultants (phis[0..6]: pair 1-2, phis[7..13]: pair 3-4, NaN for none), as
   forward._solve_set_python. Returns the number of solutions written to out (at most
   SOLUTION_BOUND) or a status: -1 continuum (every route degenerate or continuum, one at
   least a continuum), -2 degenerate. */
static int fk_set(const FKParams *base, const double theta[4], const double *phis,
                  const int8_t *degenerate, int dropped, double precision, Solution *out)
{
    FKParams P = *base;
    double psi[4];
    to_psi(theta, psi);
    BranchEq eq[4];
    for (int i = 0; i < 4; i++) {
        branch_eq(psi[i], i, P.l, P.e1, P.e2, &eq[i]);
        P.cpsi[i] = cos(psi[i]);
        P.spsi[i] = sin(psi[i]);
    }
    int used[4], m = 0;
    for (int i = 0; i < 4; i++)
        if (i != dropped) used[m++] = i;
    /* routes (pair, third): all four inputs use (0,1,2), (0,1,3), (2,3,0), (2,3,1) */
    int routes[4][2], nr;
    if (dropped < 0) {
        routes[0][0] = 0; routes[0][1] = 2;  routes[1][0] = 0; routes[1][1] = 3;
        routes[2][0] = 2; routes[2][1] = 0;  routes[3][0] = 2; routes[3][1] = 1;
        nr = 4;
    } else {
        int pair = (dropped >= 2) ? 0 : 2;
        routes[0][0] = pair;
        routes[0][1] = (pair == 0) ? (dropped == 2 ? 3 : 2) : (dropped == 0 ? 1 : 0);
        nr = 1;
    }
    Candidate cand[FK_MAX_CANDIDATES];
    int nc = 0, degenerate_routes = 0, continuum_routes = 0;
    for (int r = 0; r < nr; r++) {
        int pair = routes[r][0], slot = pair == 0 ? 0 : 1;
        if (degenerate[slot]) { degenerate_routes++; continue; }
        int got = route_candidates(&P, eq, phis + 7 * slot, pair, routes[r][1], cand + nc,
                                   FK_MAX_CANDIDATES - nc);
        if (got < 0) { continuum_routes++; continue; }
        nc += got;
    }
    if (degenerate_routes + continuum_routes == nr) return continuum_routes ? -1 : -2;
    /* candidates in the domain, each once (the four routes find the same roots) */
    Candidate uniq[FK_MAX_CANDIDATES];
    int nu = 0;
    for (int k = 0; k < nc; k++) {
        Candidate c = cand[k];
        if (c.w <= 0 || fabs(c.beta) >= PI / 2 || fabs(wrap(c.gamma)) >= PI / 2) continue;
        int seen = 0;
        for (int u = 0; u < nu && !seen; u++)
            seen = fabs(c.beta - uniq[u].beta) < 1e-6 &&
                   fabs(wrap(c.gamma - uniq[u].gamma)) < 1e-6 && fabs(c.w - uniq[u].w) < 1e-4;
        if (!seen) uniq[nu++] = c;
    }
    int ns = 0;
    Solution sols[FK_MAX_CANDIDATES];
    for (int u = 0; u < nu; u++) {
        double x[3] = {uniq[u].beta, uniq[u].gamma, uniq[u].w}, f[4];
        double fmax = polish(&P, x, used, m, f);
        if (!in_domain(x, P.l)) continue;
        /* |f_i| <= (r_i / 2l) |theta_IK,i - theta_i| <= |theta_IK,i - theta_i| in either
           mode (F = 2 l r (cos(psi_IK - phi) - cos(psi - phi)), |cos a - cos b| <= |a - b|):
           a loop residual above the precision (and above round-off) cannot pass; with
           four inputs the polish minimised the 2-norm, whose max is at most twice the
           least max */
        double bound = precision * (m == 4 ? 2.0 : 1.0);
        if (fmax > bound * (1 + 1e-6) + 1e-14 && fmax > EXACT_LOOP_RESIDUAL * (1 + 1e-9))
            continue;
        Solution *s = &sols[ns];
        s->beta = x[0];
        s->gamma = wrap(x[1]);
        s->z0 = x[2] * cos(x[0]);
        int ok = certify(&P, theta, used, m, dropped, precision, f, s);
        /* refine.refine_minimax: polish in the acceptance metric, the largest input
           error, each iterate certified */
        for (int it = 0; !ok && m == 4 && it < MINIMAX_ITERATIONS; it++) {
            if (!minimax_iteration(&P, x, used, precision) || !in_domain(x, P.l)) break;
            loop_equations(&P, x, used, m, f, NULL, NULL);
            s->beta = x[0];
            s->gamma = wrap(x[1]);
            s->z0 = x[2] * cos(x[0]);
            ok = certify(&P, theta, used, m, dropped, precision, f, s);
        }
        ns += ok;
    }
    /* stable insertion sort (forward._order) */
    for (int i = 1; i < ns; i++) {
        Solution key = sols[i];
        int j = i - 1;
        while (j >= 0 && before(&key, &sols[j])) {
            sols[j + 1] = sols[j];
            j--;
        }
        sols[j + 1] = key;
    }
    /* merge what the inputs cannot tell apart, keep the better; at most SOLUTION_BOUND */
    double merge = precision > MERGE_EXACT ? precision : MERGE_EXACT;
    int kept = 0;
    for (int k = 0; k < ns && kept < SOLUTION_BOUND; k++) {
        int dup = 0;
        for (int j = 0; j < kept && !dup; j++)
            dup = same_solution(&out[j], &sols[k], used, m, merge, P.l);
        if (!dup) out[kept++] = sols[k];
    }
    return kept;
}

/* --- roots of the pair resultants --- */

/* All complex roots of c[0] + c[1] t + ... + c[6] t^6 (c[6] != 0) by the Aberth-Ehrlich
   iteration, each stopped when |p(z)| is at the level of its round-off
   (|p(z)| <= 8 eps sum |a_j| |z|^j, Bini 1996). Returns 1 when all converged. */
static int aberth6(const double c[7], double re[6], double im[6])
{
    double a[7];
    for (int k = 0; k < 7; k++) a[k] = c[k] / c[6];
    /* starting points on circles whose radii come from the Newton polygon, the upper
       convex hull of (k, log |a_k|) (Bini 1996): about 6 iterations instead of 15 */
    int hull[7], nh = 0;
    double lg[7];
    for (int k = 0; k < 7; k++) {
        lg[k] = a[k] != 0.0 ? log(fabs(a[k])) : -INFINITY;
        if (lg[k] == -INFINITY) continue;
        while (nh >= 2) {
            int i = hull[nh - 2], j = hull[nh - 1];
            if ((lg[j] - lg[i]) * (k - i) <= (lg[k] - lg[i]) * (j - i)) nh--;
            else break;
        }
        hull[nh++] = k;
    }
    if (hull[0] != 0) return 0;   /* a zero root: left to numpy */
    double zr[6], zi[6];
    int done[6] = {0}, n = 0;
    for (int h = 0; h + 1 < nh; h++) {
        int k1 = hull[h], k2 = hull[h + 1], mult = k2 - k1;
        double r = exp((lg[k1] - lg[k2]) / mult);
        for (int j = 0; j < mult && n < 6; j++, n++) {
            double ang = 2 * PI * j / mult + 2 * PI * k1 / 6 + 0.4;
            zr[n] = r * cos(ang);
            zi[n] = r * sin(ang);
        }
    }
    if (n != 6) return 0;
    int all = 0;
    for (int it = 0; it < 500 && !all; it++) {
        all = 1;
        for (int k = 0; k < 6; k++) {
            if (done[k]) continue;
            /* Horner: p and p' at z, and the round-off bound sum |a_j| |z|^j */
            double pr = 1.0, pi = 0.0, dr = 0.0, di = 0.0;
            double az = sqrt(zr[k] * zr[k] + zi[k] * zi[k]), bound = 1.0;
            for (int j = 5; j >= 0; j--) {
                double ndr = dr * zr[k] - di * zi[k] + pr, ndi = dr * zi[k] + di * zr[k] + pi;
                dr = ndr; di = ndi;
                double npr = pr * zr[k] - pi * zi[k] + a[j], npi = pr * zi[k] + pi * zr[k];
                pr = npr; pi = npi;
                bound = bound * az + fabs(a[j]);
            }
            if (sqrt(pr * pr + pi * pi) <= 8 * 2.220446049250313e-16 * bound) { done[k] = 1; continue; }
            all = 0;
            /* Newton ratio p / p' */
            double den = dr * dr + di * di;
            if (den == 0.0) return 0;
            double nr = (pr * dr + pi * di) / den, ni = (pi * dr - pr * di) / den;
            /* sum over the other roots of 1 / (z_k - z_j) */
            double sr = 0.0, si = 0.0;
            for (int j = 0; j < 6; j++) {
                if (j == k) continue;
                double xr = zr[k] - zr[j], xi = zi[k] - zi[j], d2 = xr * xr + xi * xi;
                if (d2 == 0.0) return 0;
                sr += xr / d2;
                si -= xi / d2;
            }
            /* w = N / (1 - N S) */
            double qr = 1.0 - (nr * sr - ni * si), qi = -(nr * si + ni * sr);
            double q2 = qr * qr + qi * qi;
            if (q2 == 0.0) return 0;
            double wr = (nr * qr + ni * qi) / q2, wi = (ni * qr - nr * qi) / q2;
            zr[k] -= wr;
            zi[k] -= wi;
            if (!(isfinite(zr[k]) && isfinite(zi[k]))) return 0;
        }
    }
    for (int k = 0; k < 6; k++) { re[k] = zr[k]; im[k] = zi[k]; }
    return all;
}

/* forward.real_roots_phi for one sextic whose terms are of size `natural` ((2l)^4):
   writes phis[7] (NaN padded) and returns 0, 1 if it vanishes (degenerate: its largest
   coefficient at most 1e-12 natural), 2 if the numpy path must take it (degree drop or
   no convergence). */
static int sextic_phis(const double c[7], double phis[7], double natural)
{
    for (int k = 0; k < 7; k++) phis[k] = NAN;
    double scale = 0.0;
    for (int k = 0; k < 7; k++) scale = fabs(c[k]) > scale ? fabs(c[k]) : scale;
    if (!(scale > 1e-12 * natural && scale > 0.0) || !isfinite(scale)) return 1;
    for (int k = 0; k < 7; k++)
        if (c[k] != c[k]) return 1;
    if (!(fabs(c[6] / scale) > 1e-13)) return 2;
    double re[6] = {0}, im[6] = {0};
    if (!aberth6(c, re, im)) return 2;
    int n = 0;
    for (int k = 0; k < 6; k++) {
        double mag = sqrt(re[k] * re[k] + im[k] * im[k]);
        if (fabs(im[k]) <= 1e-6 * (mag > 1.0 ? mag : 1.0)) phis[n++] = 2 * atan(re[k]);
    }
    return 0;
}

static void write_solutions(const Solution *sols, int got, Py_ssize_t s, double *beta,
                            double *gamma, double *z0, double *res, double *clo,
                            double *cond, double *pred, int8_t *modes)
{
    for (int j = 0; j < got; j++) {
        Py_ssize_t at = s * SOLUTION_BOUND + j;
        beta[at] = sols[j].beta; gamma[at] = sols[j].gamma; z0[at] = sols[j].z0;
        res[at] = sols[j].residual; clo[at] = sols[j].closure; cond[at] = sols[j].conditioning;
        pred[2 * at] = sols[j].predicted[0]; pred[2 * at + 1] = sols[j].predicted[1];
        for (int i = 0; i < 4; i++) modes[4 * at + i] = sols[j].modes[i];
    }
}

static PyObject *py_fk_solve(PyObject *self, PyObject *args)
{
    PyObject *o[12];
    int dropped;
    double precision, l, e1, e2;
    Py_ssize_t s0, s1;
    (void)self;
    if (!unpack(args, 12, o, "idnnddd", &dropped, &precision, &s0, &s1, &l, &e1, &e2))
        return NULL;
    Py_ssize_t n4 = length_of(o[0]);
    if (n4 < 0) return NULL;
    Py_ssize_t n = n4 / 4;
    if (n == 0 || s0 < 0 || s1 > n || s0 > s1 || dropped < -1 || dropped > 3 ||
        !(precision >= 0)) {
        PyErr_SetString(PyExc_ValueError, "fk_solve: inconsistent sizes or arguments");
        return NULL;
    }
    const Py_ssize_t k = SOLUTION_BOUND;
    Buf b[12];
    Py_ssize_t sizes[12] = {4 * n, 14 * n, 2 * n, n * k, n * k, n * k, n * k, n * k, n * k,
                            2 * n * k, 4 * n * k, n};
    Py_ssize_t items[12] = {8, 8, 1, 8, 8, 8, 8, 8, 8, 8, 1, 8};
    int ok = get_buffers(o, b, 12, sizes, items, 3, 0x6u, "fk_solve");
    if (ok) {
        FKParams P;
        memset(&P, 0, sizeof P);
        P.l = l; P.e1 = e1; P.e2 = e2;
        const double *theta = DPTR(b[0]), *given = DPTR(b[1]);
        const int8_t *deg = b[2].held ? (const int8_t *)b[2].view.buf : NULL;
        double *beta = DPTR(b[3]), *gamma = DPTR(b[4]), *z0 = DPTR(b[5]), *res = DPTR(b[6]),
               *clo = DPTR(b[7]), *cond = DPTR(b[8]), *pred = DPTR(b[9]);
        int8_t *modes = (int8_t *)b[10].view.buf;
        int64_t *count = (int64_t *)b[11].view.buf;
        Py_BEGIN_ALLOW_THREADS
        Solution sols[SOLUTION_BOUND];
        for (Py_ssize_t s = s0; s < s1; s++) {
            const double *th = theta + 4 * s;
            double phis[14];
            int8_t dg[2] = {0, 0};
            int defer = 0;
            if (given) {
                memcpy(phis, given + 14 * s, sizeof phis);
                if (deg) { dg[0] = deg[2 * s]; dg[1] = deg[2 * s + 1]; }
            } else {
                double psi[4], coeffs[14];
                BranchEq c[4];
                to_psi(th, psi);
                for (int i = 0; i < 4; i++) branch_eq(psi[i], i, l, e1, e2, &c[i]);
                for (int slot = 0; slot < 2; slot++) {
                    for (int j = 0; j < 7; j++) phis[7 * slot + j] = NAN;
                    /* the pair is used unless a branch of the other pair is dropped */
                    int needed = dropped < 0 || (slot == 0 ? dropped >= 2 : dropped < 2);
                    if (!needed) continue;
                    pair_sextic(&c[2 * slot], &c[2 * slot + 1], coeffs + 7 * slot);
                    int st = sextic_phis(coeffs + 7 * slot, phis + 7 * slot,
                                         (2 * l) * (2 * l) * (2 * l) * (2 * l));
                    if (st == 1) dg[slot] = 1;
                    if (st == 2) defer = 1;
                }
            }
            if (defer) { count[s] = -4; continue; }
            int got = fk_set(&P, th, phis, dg, dropped, precision, sols);
            count[s] = got;
            write_solutions(sols, got, s, beta, gamma, z0, res, clo, cond, pred, modes);
        }
        Py_END_ALLOW_THREADS
    }
    release(b, 12);
    if (!ok) return NULL;
    Py_RETURN_NONE;
}

/* The docstrings of the module's functions */

PyDoc_STRVAR(transmission_doc,
"transmission(beta, gamma, z0, lam, eta, sine, paper, best, l, e1, e2) -> int\n\n"
"Closed-form transmission indices at n poses (float64 contiguous inputs of length n).\n"
"lam (n*4), eta (n*12) and sine (n*6, the locks' conditioning) are written when all\n"
"three are given (else None); paper and best (n) receive Gamma of the two readings when\n"
"both are given (else None). Poses out of reach give NaN; returns their number.");

PyDoc_STRVAR(velocity_doc,
"velocity(beta, gamma, z0, T, G, J, Ga, Ja, theta, joint, reach, l, e1, e2, signs) -> int\n\n"
"T, theta, joint, reach: n*4; G, J, Ga, Ja: n*12 (float64, written). signs: 4 floats\n"
"(+1 out, -1 in). Any output may be None (not written; theta and joint both None: their\n"
"angles are not computed). Branches that cannot reach give NaN (reach is kept); returns\n"
"their number.");

PyDoc_STRVAR(singularity_grid_doc,
"singularity_grid(cos_b, sin_b, cos_g, sin_g, z, sig0..sig7, reach, reachable, b0, b1,\n"
"                 l, e1, e2, signs)\n\n"
"Rows b0..b1 of a (nb, ng, nz) grid: sigma_min, sigma_max of G_paper, G_actuated,\n"
"J_paper, J_actuated (sig0..sig7, float64 (nb, ng, nz)), the largest r_i/2l and\n"
"reachable (uint8).");

PyDoc_STRVAR(singularity_poses_doc,
"singularity_poses(cos_b, sin_b, cos_g, sin_g, z, sig, reach, reachable, l, e1, e2, signs)\n\n"
"The measures at n poses: sig (n*12: the three singular values, largest first, of\n"
"G_paper, G_actuated, J_paper, J_actuated), reach (n), reachable (n, uint8). Returns\n"
"the number of poses out of reach.");

PyDoc_STRVAR(workspace_grid_doc,
"workspace_grid(cos_b, sin_b, cos_g, sin_g, z, regular, base, platform, ends, middle,\n"
"               ujoint, b0, b1, l, e1, e2, lo, hi, use_reach)\n\n"
"Rows b0..b1 of a (nb, ng, nz) workspace grid (workspace.search._search_block fused):\n"
"regular (uint8) and the largest joint angle of each reading (float32 (nb, ng, nz), NaN\n"
"where not regular; None: not computed). The margin test is lo <= r <= hi, r > 0, or\n"
"the reach test alone when use_reach.");

PyDoc_STRVAR(workspace_poses_doc,
"workspace_poses(cos_b, sin_b, cos_g, sin_g, z, ok, angles, l, e1, e2, lo, hi, use_reach)\n\n"
"At n poses: ok (uint8) and the largest joint angle of the five readings (n*5 float64,\n"
"base, platform, ends, middle, ujoint; not masked).");

PyDoc_STRVAR(fk_sextics_doc,
"fk_sextics(theta, out, l, e1, e2)\n\n"
"theta (n*4 float64: theta13, theta23, theta32, theta42) -> out (n*2*7): the pair\n"
"resultants of branches 1-2 (phi = gamma) and 3-4 (phi = beta), low order first.");

PyDoc_STRVAR(fk_solve_doc,
"fk_solve(theta, phis, degenerate, beta, gamma, z0, residual, closure, conditioning,\n"
"         predicted, modes, count, dropped, precision, s0, s1, l, e1, e2)\n\n"
"Forward kinematics of the input sets s0..s1 of n. theta (n*4 float64); phis (n*14:\n"
"the real roots phi of the pair resultants 1-2 and 3-4, 7 slots each, NaN for none) or\n"
"None to find them here (Aberth iteration); degenerate (n*2 int8, ignored with phis\n"
"None); dropped -1 (all four inputs) or 0..3; precision [rad] (0: exact inputs).\n"
"Outputs, SOLUTION_BOUND = 12 slots per set: beta, gamma, z0, residual, closure,\n"
"conditioning (n*12 float64), predicted (n*12*2), modes (n*12*4 int8: 0 out, 1 in,\n"
"-1 none); count (n int64): the number of solutions, or -1 continuum, -2 degenerate,\n"
"-4 roots left to numpy.");

static PyMethodDef methods[] = {
    {"transmission", py_transmission, METH_VARARGS, transmission_doc},
    {"velocity", py_velocity, METH_VARARGS, velocity_doc},
    {"singularity_grid", py_singularity_grid, METH_VARARGS, singularity_grid_doc},
    {"singularity_poses", py_singularity_poses, METH_VARARGS, singularity_poses_doc},
    {"workspace_grid", py_workspace_grid, METH_VARARGS, workspace_grid_doc},
    {"workspace_poses", py_workspace_poses, METH_VARARGS, workspace_poses_doc},
    {"fk_sextics", py_fk_sextics, METH_VARARGS, fk_sextics_doc},
    {"fk_solve", py_fk_solve, METH_VARARGS, fk_solve_doc},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "urr2rru._kernels",
    "Compiled kernels of urr2rru: transmission, velocity, singularity, forward kinematics "
    "(see _kernels.c).", -1, methods,
};

PyMODINIT_FUNC PyInit__kernels(void)
{
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    if (PyModule_AddObject(m, "STRETCH_TOLERANCE", PyFloat_FromDouble(STRETCH_TOLERANCE)) < 0 ||
        PyModule_AddObject(m, "K2_LIMIT", PyFloat_FromDouble(K2_LIMIT)) < 0 ||
        PyModule_AddObject(m, "EXACT_LOOP_RESIDUAL", PyFloat_FromDouble(EXACT_LOOP_RESIDUAL)) < 0 ||
        PyModule_AddObject(m, "MERGE_EXACT", PyFloat_FromDouble(MERGE_EXACT)) < 0 ||
        PyModule_AddIntConstant(m, "SOLUTION_BOUND", SOLUTION_BOUND) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
