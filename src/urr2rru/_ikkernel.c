/*
 * Compiled kernels of the inverse kinematics of the 2URR-2RRU mechanism for a block of
 * poses, each one fused loop: urr2rru.position.input_angles (the four input angles of
 * paper eq 20) and the full record of urr2rru.position.inverse_kinematics (inputs,
 * proximal and middle-joint angles, elbows and platform joints).
 *
 * The one deliberate second copy of the chords of urr2rru.geometry.chord_components
 * and of the distal link of urr2rru.geometry.branch_links (the numpy kernel of
 * urr2rru.position.kernel uses those, and stays the fallback; the tests compare both
 * kernels with inverse_kinematics). For branch i with chord (h, v) of squared length r2,
 * k = s_i sqrt(4 l^2 / r2 - 1) (s_i = +1 elbow out, -1 elbow in) and the distal
 * angle is psi = atan2(v - h k, h + v k); theta23 = pi - psi_2.
 *
 * The arithmetic is plain IEEE (no -ffast-math). tan and atan2 are declared
 * SIMD-callable so that GCC vectorizes the loop with glibc's libmvec (accuracy
 * within 4 ulp); target_clones builds AVX-512, AVX2 and baseline versions and
 * picks one at load time. No Python object is touched inside the loop, which
 * runs without the GIL, so blocks can run on several threads.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stddef.h>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((simd("notinbranch"))) double atan2(double, double);
__attribute__((simd("notinbranch"))) double tan(double);
#define URR2RRU_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define URR2RRU_CLONES
#endif

/* The reach limit on k2 = (4l^2 - r^2)/r^2: -2 * urr2rru.geometry.STRETCH_TOLERANCE
   (r <= 2l (1 + tol)); exported as K2_LIMIT and held to the Python constant by a test. */
#define K2_LIMIT (-2e-12)

/* 1 if a branch cannot span its chord: k2 below the limit, r = 0, or NaN */
static inline int unreachable(double k2) { return !((k2 >= K2_LIMIT) & (k2 < HUGE_VAL)); }

/* sqrt of (4l^2 - r^2)/r^2, with round-off at full stretch clamped to 0 */
static inline double stretch(double k2) { return sqrt(k2 > 0.0 ? k2 : 0.0); }

URR2RRU_CLONES
static Py_ssize_t angles(const double *restrict b, const double *restrict g,
                         const double *restrict z, double *restrict o0, double *restrict o1,
                         double *restrict o2, double *restrict o3, Py_ssize_t n,
                         double l, double e1, double e2, const double s[4])
{
    const double L2 = 4.0 * l * l, half_pi = 1.5707963267948966;
    const double s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
    Py_ssize_t bad = 0;
#pragma omp simd reduction(+:bad)
    for (Py_ssize_t i = 0; i < n; i++) {
        /* |beta|, |gamma| < pi/2 and z0 > 0 (NaN fails every comparison; & rather
           than && keeps the loop free of branches, hence vectorizable) */
        bad += !((fabs(b[i]) < half_pi) & (fabs(g[i]) < half_pi) & (z[i] > 0.0));
        double tb = tan(0.5 * b[i]), tg = tan(0.5 * g[i]);
        double db = 2.0 / (1.0 + tb * tb), dg = 2.0 / (1.0 + tg * tg);
        double cb = db - 1.0, sb = tb * db, cg = dg - 1.0, sg = tg * dg;
        double w = z[i] / cb, x0 = w * sb;          /* z0 sec(beta), z0 tan(beta) */
        double h12 = e2 - e1 * cg, h34 = e2 - e1 * cb;
        double v1 = w - e1 * sg, v2 = w + e1 * sg;
        double h3 = h34 + x0, h4 = h34 - x0;
        double v3 = z[i] + e1 * sb, v4 = z[i] - e1 * sb;
        double q1 = L2 / (h12 * h12 + v1 * v1) - 1.0, q2 = L2 / (h12 * h12 + v2 * v2) - 1.0;
        double q3 = L2 / (h3 * h3 + v3 * v3) - 1.0, q4 = L2 / (h4 * h4 + v4 * v4) - 1.0;
        bad += unreachable(q1) + unreachable(q2) + unreachable(q3) + unreachable(q4);
        double k1 = s0 * stretch(q1), k2 = s1 * stretch(q2);
        double k3 = s2 * stretch(q3), k4 = s3 * stretch(q4);
        o0[i] = atan2(v1 - h12 * k1, h12 + v1 * k1);
        o1[i] = atan2(v2 - h12 * k2, -(h12 + v2 * k2));   /* theta23 = pi - psi2 */
        o2[i] = atan2(v3 - h3 * k3, h3 + v3 * k3);
        o3[i] = atan2(v4 - h4 * k4, h4 + v4 * k4);
    }
    return bad;
}

/* One branch j of the full record of pose i: links p = ((h - k v)/2, (v + k h)/2),
   d = (h, v) - p (urr2rru.geometry.branch_links), k = s_j sqrt(k2); psi_d, psi_p their
   angles; the input (FLIP_D: from the other side, theta23 = pi - psi_2), the proximal angle
   (FLIP_P: theta22, theta41 from the other side, eq 16) and the middle joint psi_d - psi_p
   wrapped to (-pi, pi]. Leaves p_h, p_v in PH, PV for the elbow. */
#define BRANCH(j, h, v, FLIP_D, FLIP_P, PH, PV)                                           \
    do {                                                                                \
        double q_ = L2 / ((h) * (h) + (v) * (v)) - 1.0;                                 \
        bad += unreachable(q_);                                                         \
        double k_ = s[j] * stretch(q_);                                                 \
        PH = 0.5 * ((h) - k_ * (v));                                                    \
        PV = 0.5 * ((v) + k_ * (h));                                                    \
        double dh_ = (h) - PH, dv_ = (v) - PV;                                          \
        double psi_d = atan2(dv_, dh_), psi_p = atan2(PV, PH);                          \
        theta[4 * i + (j)] = (FLIP_D) ? atan2(dv_, -dh_) : psi_d;                       \
        proximal[4 * i + (j)] = (FLIP_P) ? atan2(PV, -PH) : psi_p;                      \
        double jt_ = psi_d - psi_p;                                                     \
        jt_ = jt_ > pi ? jt_ - two_pi : jt_;                                            \
        joint[4 * i + (j)] = jt_ <= -pi ? jt_ + two_pi : jt_;                           \
    } while (0)

URR2RRU_CLONES
static Py_ssize_t full(const double *restrict b, const double *restrict g,
                       const double *restrict z, double *restrict theta,
                       double *restrict proximal, double *restrict joint,
                       double *restrict elbows, double *restrict platform, Py_ssize_t n,
                       double l, double e1, double e2, const double s[4])
{
    const double L2 = 4.0 * l * l, half_pi = 1.5707963267948966;
    const double pi = 3.141592653589793, two_pi = 6.283185307179586;
    Py_ssize_t bad = 0;
#pragma omp simd reduction(+:bad)
    for (Py_ssize_t i = 0; i < n; i++) {
        bad += !((fabs(b[i]) < half_pi) & (fabs(g[i]) < half_pi) & (z[i] > 0.0));
        double tb = tan(0.5 * b[i]), tg = tan(0.5 * g[i]);
        double db = 2.0 / (1.0 + tb * tb), dg = 2.0 / (1.0 + tg * tg);
        double cb = db - 1.0, sb = tb * db, cg = dg - 1.0, sg = tg * dg;
        double w = z[i] / cb, x0 = w * sb;          /* z0 sec(beta), z0 tan(beta) */
        double h12 = e2 - e1 * cg, h34 = e2 - e1 * cb;
        double v1 = w - e1 * sg, v2 = w + e1 * sg;
        double h3 = h34 + x0, h4 = h34 - x0;
        double v3 = z[i] + e1 * sb, v4 = z[i] - e1 * sb;
        double p1h, p1v, p2h, p2v, p3h, p3v, p4h, p4v;
        BRANCH(0, h12, v1, 0, 0, p1h, p1v);
        BRANCH(1, h12, v2, 1, 1, p2h, p2v);
        BRANCH(2, h3, v3, 0, 0, p3h, p3v);
        BRANCH(3, h4, v4, 0, 1, p4h, p4v);
        /* E = B + p_h inward + p_v down, A = B + h inward + v down (inward +Y, -Y, +X, -X;
           down (sin beta, 0, cos beta) for branches 1, 2 and +Z for 3, 4) */
        double *E = elbows + 12 * i, *A = platform + 12 * i;
        E[0] = p1v * sb;  E[1] = p1h - e2;  E[2] = p1v * cb;
        E[3] = p2v * sb;  E[4] = e2 - p2h;  E[5] = p2v * cb;
        E[6] = p3h - e2;  E[7] = 0.0;       E[8] = p3v;
        E[9] = e2 - p4h;  E[10] = 0.0;      E[11] = p4v;
        A[0] = v1 * sb;   A[1] = h12 - e2;  A[2] = v1 * cb;
        A[3] = v2 * sb;   A[4] = e2 - h12;  A[5] = v2 * cb;
        A[6] = h3 - e2;   A[7] = 0.0;       A[8] = v3;
        A[9] = e2 - h4;   A[10] = 0.0;      A[11] = v4;
    }
    return bad;
}

static int check_buffer(Py_buffer *view, Py_ssize_t n, const char *name)
{
    if (view->len != n * (Py_ssize_t)sizeof(double) || view->itemsize != sizeof(double)) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd contiguous float64 values", name, n);
        return 0;
    }
    return 1;
}

PyDoc_STRVAR(input_angles_doc,
"input_angles(beta, gamma, z0, out0, out1, out2, out3, l, e1, e2, signs) -> int\n\n"
"Write theta13, theta23, theta32, theta42 [rad] of each pose into out0..out3\n"
"(contiguous float64 buffers of equal length); signs: 4 floats, +1 elbow out,\n"
"-1 elbow in. Returns the number of failed checks (invalid or unreachable\n"
"poses); 0 when every output is valid.");

static PyObject *input_angles(PyObject *self, PyObject *args)
{
    Py_buffer v[7];
    double l, e1, e2, s[4];
    (void)self;
    if (!PyArg_ParseTuple(args, "y*y*y*w*w*w*w*ddd(dddd)", &v[0], &v[1], &v[2], &v[3], &v[4],
                          &v[5], &v[6], &l, &e1, &e2, &s[0], &s[1], &s[2], &s[3]))
        return NULL;
    Py_ssize_t n = v[0].len / (Py_ssize_t)sizeof(double), bad = -1;
    static const char *names[7] = {"beta", "gamma", "z0", "out0", "out1", "out2", "out3"};
    int ok = 1;
    for (int j = 0; j < 7 && ok; j++)
        ok = check_buffer(&v[j], n, names[j]);
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        bad = angles(v[0].buf, v[1].buf, v[2].buf, v[3].buf, v[4].buf, v[5].buf, v[6].buf, n,
                     l, e1, e2, s);
        Py_END_ALLOW_THREADS
    }
    for (int j = 0; j < 7; j++)
        PyBuffer_Release(&v[j]);
    return ok ? PyLong_FromSsize_t(bad) : NULL;
}

PyDoc_STRVAR(inverse_full_doc,
"inverse_full(beta, gamma, z0, theta, proximal, joint, elbows, platform, l, e1, e2, signs)\n"
"-> int\n\n"
"Write the record of inverse_kinematics for n poses: theta, proximal, joint (n x 4,\n"
"pose-major, [rad]; the middle joint wrapped to (-pi, pi]), elbows and platform\n"
"(n x 4 x 3 [mm]), all contiguous float64; signs: 4 floats, +1 elbow out, -1 elbow in.\n"
"Returns the number of failed checks (invalid or unreachable poses).");

static PyObject *inverse_full(PyObject *self, PyObject *args)
{
    Py_buffer v[8];
    double l, e1, e2, s[4];
    (void)self;
    if (!PyArg_ParseTuple(args, "y*y*y*w*w*w*w*w*ddd(dddd)", &v[0], &v[1], &v[2], &v[3], &v[4],
                          &v[5], &v[6], &v[7], &l, &e1, &e2, &s[0], &s[1], &s[2], &s[3]))
        return NULL;
    Py_ssize_t n = v[0].len / (Py_ssize_t)sizeof(double), bad = -1;
    static const char *names[8] = {"beta", "gamma", "z0", "theta", "proximal", "joint",
                                   "elbows", "platform"};
    static const Py_ssize_t per[8] = {1, 1, 1, 4, 4, 4, 12, 12};
    int ok = 1;
    for (int j = 0; j < 8 && ok; j++)
        ok = check_buffer(&v[j], per[j] * n, names[j]);
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        bad = full(v[0].buf, v[1].buf, v[2].buf, v[3].buf, v[4].buf, v[5].buf, v[6].buf,
                   v[7].buf, n, l, e1, e2, s);
        Py_END_ALLOW_THREADS
    }
    for (int j = 0; j < 8; j++)
        PyBuffer_Release(&v[j]);
    return ok ? PyLong_FromSsize_t(bad) : NULL;
}

static PyMethodDef methods[] = {
    {"input_angles", input_angles, METH_VARARGS, input_angles_doc},
    {"inverse_full", inverse_full, METH_VARARGS, inverse_full_doc},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "urr2rru._ikkernel",
    "Compiled kernel of urr2rru.position.input_angles (see _ikkernel.c).", -1, methods,
};

PyMODINIT_FUNC PyInit__ikkernel(void)
{
    PyObject *m = PyModule_Create(&module);
    if (m != NULL && PyModule_AddObject(m, "K2_LIMIT", PyFloat_FromDouble(K2_LIMIT)) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
