/* ---- Python binding: the same for every robot. ----
 *
 * The file that includes this part (<name>_ik_py.c) includes Python.h first, then the solver (DOF,
 * TARGETS), and defines IK_MAX_SOLUTIONS, the entry points IK_SOLVE_EX, IK_SOLVE_BATCH, IK_FK
 * (IK_SOLVE_SEEDED for a numeric solver) and the module's name (IK_MODULE, IK_MODULE_INIT).
 *
 * Functions (the loader <name>_ik_c.py wraps them; a pose the binding cannot read fast gives None, or
 * goes to the fallback, and the loader reads it with the Python module's checks, which name the problem):
 *   solve(pose, *, all_turns=False, ignore_limits=False) -> the joint vectors, a float64 array (n, DOF)
 *       when built with IK_NUMPY, else a list of lists; a pose it cannot read goes to the fallback set by
 *       set_fallback(f), f(pose, flags, seed, free, weights); with seed=, free= or weights= it goes
 *       there too
 *   solve_ex(pose, flags, capacity) -> (solutions, status, singular, free_mask, representative), or None
 *   solve_free(pose, free, flags, capacity) -> the same, a redundant arm's free joints at `free`
 *       (IK_SOLVE_FREE, IK_FREE_COUNT)
 *   solve_near(pose, seed or None, weights or None, flags, capacity) -> the same, the solutions
 *       nearest the seed first (weighted), searched over the free joint (IK_SOLVE_NEAR)
 *   solve_seeded(pose, seed or None, restarts, flags, capacity) -> (solutions, status, free_mask), or None
 *   solve_batch(poses, count, flags, solutions, capacity, counts) -> total: float64 (count, 16 * TARGETS)
 *       in, float64 (count, capacity, DOF) and int (count,) written, without the GIL
 *   branch(pose, free or None, q) -> the closed form's branch code of q at the pose, -1 for none, or
 *       None where the pose is not read (IK_BRANCH)
 *   fk(q) -> the 16 * TARGETS entries of the task frames' poses, row-major
 */

#ifdef IK_NUMPY /* the loader defines it where numpy is installed: solve() returns an array */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#endif

/* One real number: a Python float, or an int a double holds; 0 (no exception left) otherwise. */
static int binding_number(PyObject *item, double *value)
{
    if (PyFloat_CheckExact(item)) {
        *value = PyFloat_AS_DOUBLE(item);
        return 1;
    }
    if (PyLong_CheckExact(item)) {
        *value = PyLong_AsDouble(item);
        if (*value == -1.0 && PyErr_Occurred()) {
            PyErr_Clear();
            return 0;
        }
        return 1;
    }
    return 0;
}

/* n numbers from a list or tuple of exactly n of them into out. */
static int binding_numbers(PyObject *sequence, Py_ssize_t n, double *out)
{
    if (!(PyList_CheckExact(sequence) || PyTuple_CheckExact(sequence)) || PySequence_Fast_GET_SIZE(sequence) != n) return 0;
    PyObject **items = PySequence_Fast_ITEMS(sequence);
    for (Py_ssize_t i = 0; i < n; ++i)
        if (!binding_number(items[i], out + i)) return 0;
    return 1;
}

/* A float64 buffer of TARGETS 4x4 matrices: shape (4, 4) for one target, (TARGETS, 4, 4) for several;
 * any strides. */
static int binding_buffer(PyObject *obj, double *pose)
{
    Py_buffer view;
    int ok;
    if (PyObject_GetBuffer(obj, &view, PyBUF_RECORDS_RO) != 0) {
        PyErr_Clear();
        return 0;
    }
    ok = view.itemsize == 8 && view.format && (view.format[0] == 'd' || (view.format[0] == '=' && view.format[1] == 'd'))
         && view.ndim == (TARGETS == 1 ? 2 : 3) && (view.ndim == 2 || view.shape[0] == TARGETS)
         && view.shape[view.ndim - 2] == 4 && view.shape[view.ndim - 1] == 4;
    if (ok) {
        const Py_ssize_t s2 = view.strides[view.ndim - 2], s1 = view.strides[view.ndim - 1];
        const Py_ssize_t s3 = view.ndim == 3 ? view.strides[0] : 0;
        for (int t = 0; t < TARGETS; ++t)
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) {
                    const char *at = (const char *)view.buf + t * s3 + i * s2 + j * s1;
                    memcpy(pose + 16 * t + 4 * i + j, at, sizeof(double));
                }
    }
    PyBuffer_Release(&view);
    return ok;
}

/* 4 rows of 4 numbers (a list or tuple of lists or tuples) into pose[0..15]. */
static int binding_rows_of(PyObject *obj, double *pose)
{
    if (!(PyList_CheckExact(obj) || PyTuple_CheckExact(obj)) || PySequence_Fast_GET_SIZE(obj) != 4) return 0;
    for (int i = 0; i < 4; ++i)
        if (!binding_numbers(PySequence_Fast_ITEMS(obj)[i], 4, pose + 4 * i)) return 0;
    return 1;
}

/* The pose as 16 * TARGETS doubles: a float64 array, or 4 rows of 4 numbers (a list of TARGETS such
 * matrices for several targets). */
static int binding_pose(PyObject *obj, double *pose)
{
    if (PyList_CheckExact(obj) || PyTuple_CheckExact(obj)) {
        if (TARGETS == 1) return binding_rows_of(obj, pose);
        if (PySequence_Fast_GET_SIZE(obj) != TARGETS) return 0;
        for (int t = 0; t < TARGETS; ++t)
            if (!binding_rows_of(PySequence_Fast_ITEMS(obj)[t], pose + 16 * t)) return 0;
        return 1;
    }
    /* numpy's arrays and matrices only: a masked array's buffer holds its masked entries too */
    return (strcmp(Py_TYPE(obj)->tp_name, "numpy.ndarray") == 0 || strcmp(Py_TYPE(obj)->tp_name, "numpy.matrix") == 0)
           && binding_buffer(obj, pose);
}

/* The first n rows of DOF values as a list of lists. */
static PyObject *binding_rows(const double *values, int n)
{
    PyObject *rows = PyList_New(n);
    if (!rows) return NULL;
    for (int k = 0; k < n; ++k) {
        PyObject *row = PyList_New(DOF);
        if (!row) {
            Py_DECREF(rows);
            return NULL;
        }
        for (int j = 0; j < DOF; ++j) {
            PyObject *v = PyFloat_FromDouble(values[DOF * k + j]);
            if (!v) {
                Py_DECREF(row);
                Py_DECREF(rows);
                return NULL;
            }
            PyList_SET_ITEM(row, j, v);
        }
        PyList_SET_ITEM(rows, k, row);
    }
    return rows;
}

/* The first n rows of DOF values as solve() returns them: a float64 array of shape (n, DOF) where the
 * binding is built with numpy (one object, not n lists of DOF floats), else a list of lists. */
static PyObject *binding_solutions(const double *values, int n)
{
#ifdef IK_NUMPY
    npy_intp shape[2] = {n, DOF};
    PyObject *array = PyArray_SimpleNew(2, shape, NPY_DOUBLE);
    if (array && n > 0) memcpy(PyArray_DATA((PyArrayObject *)array), values, sizeof(double) * DOF * (size_t)n);
    return array;
#else
    return binding_rows(values, n);
#endif
}

/* Room for `capacity` solutions: on the stack for the usual count, else from the heap. */
static double *binding_room(double *stack, int capacity)
{
    if (capacity <= IK_MAX_SOLUTIONS) return stack;
    return (double *)PyMem_Malloc(sizeof(double) * DOF * (size_t)capacity);
}

/* Called with (pose, flags) where the binding cannot read a pose or it is no rigid transform: the
 * loader's reader, which names the problem (set_fallback). */
static PyObject *binding_fallback = NULL;

static PyObject *binding_set_fallback(PyObject *self, PyObject *callable)
{
    (void)self;
    Py_XINCREF(callable);
    Py_XSETREF(binding_fallback, callable);
    Py_RETURN_NONE;
}

/* solve(pose, *, seed=None, free=None, weights=None, all_turns=False, ignore_limits=False): the
 * solutions (binding_solutions); with a seed (nearest it first), weights or free values, the
 * loader's solve_all does it. */
static PyObject *binding_solve(PyObject *self, PyObject *const *args, Py_ssize_t nargs, PyObject *kwnames)
{
    double pose[16 * TARGETS], stack[DOF * IK_MAX_SOLUTIONS];
    int flags = 0, n, capacity = IK_MAX_SOLUTIONS;
    PyObject *rows, *seed = Py_None, *free = Py_None, *weights = Py_None;
    (void)self;
    PyObject *pose_obj = nargs == 1 ? args[0] : NULL;
    if (nargs > 1) {
        PyErr_SetString(PyExc_TypeError, "solve(pose, *, all_turns=False, ignore_limits=False)");
        return NULL;
    }
    for (Py_ssize_t k = 0; kwnames && k < PyTuple_GET_SIZE(kwnames); ++k) {
        const char *name = PyUnicode_AsUTF8(PyTuple_GET_ITEM(kwnames, k));
        if (name && strcmp(name, "pose") == 0 && !pose_obj) {
            pose_obj = args[nargs + k];
            continue;
        }
        if (name && (strcmp(name, "seed") == 0 || strcmp(name, "free") == 0 || strcmp(name, "weights") == 0)) {
            *(name[0] == 's' ? &seed : name[0] == 'f' ? &free : &weights) = args[nargs + k];
            continue;
        }
        const int on = name ? PyObject_IsTrue(args[nargs + k]) : -1;
        if (!name || on < 0) return NULL;
        if (strcmp(name, "all_turns") == 0)
            flags |= on ? 1 : 0;
        else if (strcmp(name, "ignore_limits") == 0)
            flags |= on ? 2 : 0;
        else {
            PyErr_Format(PyExc_TypeError, "solve() got an unexpected keyword argument '%s'", name);
            return NULL;
        }
    }
    if (!pose_obj) {
        PyErr_SetString(PyExc_TypeError, "solve() missing 1 required argument: 'pose'");
        return NULL;
    }
    if (flags & 1) capacity = IK_MAX_ALL_TURNS;
    if (seed != Py_None || free != Py_None || weights != Py_None) goto slow;
    if (!binding_pose(pose_obj, pose)) goto slow;
    double *out = binding_room(stack, capacity);
    if (!out) return PyErr_NoMemory();
    n = IK_SOLVE_EX(pose, flags, out, capacity, 0, 0, 0, 0);
    rows = n < 0 ? NULL : binding_solutions(out, n);
    if (out != stack) PyMem_Free(out);
    if (n >= 0) return rows;
slow:
    if (!binding_fallback) {
        PyErr_SetString(PyExc_ValueError, "pose: expected a 4x4 rigid transform");
        return NULL;
    }
    return PyObject_CallFunction(binding_fallback, "OiOOO", pose_obj, flags, seed, free, weights);
}

/* (solutions, status, singular, free_mask, representative) of the pose args[0] (None when it is not
 * read) with args[at] the flags and args[at + 1] the capacity; a redundant arm's free values `free`,
 * or (near) the seed its search starts from (NULL: mid-range) and the distance's weights (NULL: 1). */
static PyObject *binding_solve_with(PyObject *const *args, Py_ssize_t at, const double *free, int near,
                                    const double *weights)
{
    double pose[16 * TARGETS], stack[DOF * IK_MAX_SOLUTIONS];
    int status = 0, singular = 0, free_mask = 0, representative = -1, n;
    PyObject *rows, *result;
    const int flags = PyLong_AsLong(args[at]), capacity = PyLong_AsLong(args[at + 1]);
    if (PyErr_Occurred()) return NULL;
    if (capacity < 0) {
        PyErr_SetString(PyExc_ValueError, "capacity: at least 0");
        return NULL;
    }
    if (!binding_pose(args[0], pose)) Py_RETURN_NONE;
    double *out = binding_room(stack, capacity);
    if (!out) return PyErr_NoMemory();
#ifdef IK_SOLVE_FREE
    n = near  ? IK_SOLVE_NEAR(pose, free, weights, flags, out, capacity, &status, &singular, &free_mask, &representative)
        : free ? IK_SOLVE_FREE(pose, free, flags, out, capacity, &status, &singular, &free_mask, &representative)
               : IK_SOLVE_EX(pose, flags, out, capacity, &status, &singular, &free_mask, &representative);
#else
    (void)free, (void)near, (void)weights;
    n = IK_SOLVE_EX(pose, flags, out, capacity, &status, &singular, &free_mask, &representative);
#endif
    rows = n < 0 ? NULL : binding_rows(out, n);
    if (out != stack) PyMem_Free(out);
    if (n < 0) Py_RETURN_NONE;
    if (!rows) return NULL;
    result = Py_BuildValue("(Niiii)", rows, status, singular, free_mask, representative);
    return result;
}

static PyObject *binding_solve_ex(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "solve_ex(pose, flags, capacity)");
        return NULL;
    }
    return binding_solve_with(args, 1, 0, 0, 0);
}

#ifdef IK_SOLVE_FREE
/* solve_free(pose, free, flags, capacity): solve_ex with a redundant arm's free joints at `free`. */
static PyObject *binding_solve_free(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    double free[IK_FREE_COUNT];
    (void)self;
    if (nargs != 4) {
        PyErr_SetString(PyExc_TypeError, "solve_free(pose, free, flags, capacity)");
        return NULL;
    }
    if (!binding_numbers(args[1], IK_FREE_COUNT, free)) {
        PyErr_Format(PyExc_ValueError, "free: expected a list of %d numbers", IK_FREE_COUNT);
        return NULL;
    }
    return binding_solve_with(args, 2, free, 0, 0);
}

/* solve_near(pose, seed or None, weights or None, flags, capacity): the solutions nearest the seed
 * first (the distance weighted), searched over a redundant arm's free joint. */
static PyObject *binding_solve_near(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    double seed[DOF], weights[DOF];
    (void)self;
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError, "solve_near(pose, seed, weights, flags, capacity)");
        return NULL;
    }
    if (args[1] != Py_None && !binding_numbers(args[1], DOF, seed)) {
        PyErr_SetString(PyExc_ValueError, "seed: expected a list of joint values");
        return NULL;
    }
    if (args[2] != Py_None && !binding_numbers(args[2], DOF, weights)) {
        PyErr_SetString(PyExc_ValueError, "weights: expected a list of DOF numbers");
        return NULL;
    }
    return binding_solve_with(args, 3, args[1] == Py_None ? 0 : seed, 1, args[2] == Py_None ? 0 : weights);
}
#endif

#ifdef IK_SOLVE_SEEDED
static PyObject *binding_solve_seeded(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    double pose[16 * TARGETS], seed[DOF], stack[DOF * IK_MAX_SOLUTIONS];
    int status = 0, free_mask = 0, n;
    PyObject *rows;
    (void)self;
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError, "solve_seeded(pose, seed, restarts, flags, capacity)");
        return NULL;
    }
    const int restarts = PyLong_AsLong(args[2]), flags = PyLong_AsLong(args[3]), capacity = PyLong_AsLong(args[4]);
    if (PyErr_Occurred()) return NULL;
    if (capacity < 0) {
        PyErr_SetString(PyExc_ValueError, "capacity: at least 0");
        return NULL;
    }
    if (args[1] != Py_None && !binding_numbers(args[1], DOF, seed)) {
        PyErr_SetString(PyExc_ValueError, "seed: expected a list of joint values");
        return NULL;
    }
    if (!binding_pose(args[0], pose)) Py_RETURN_NONE;
    double *out = binding_room(stack, capacity);
    if (!out) return PyErr_NoMemory();
    n = IK_SOLVE_SEEDED(pose, args[1] == Py_None ? 0 : seed, restarts, flags, out, capacity, &status, &free_mask);
    rows = n < 0 ? NULL : binding_rows(out, n);
    if (out != stack) PyMem_Free(out);
    if (n < 0) Py_RETURN_NONE;
    if (!rows) return NULL;
    return Py_BuildValue("(Nii)", rows, status, free_mask);
}
#endif

/* A writable (or, for the poses, readable) C-contiguous buffer of `count` items of `format`. */
static int binding_array(PyObject *obj, Py_buffer *view, int writable, char format, Py_ssize_t count, const char *what)
{
    if (PyObject_GetBuffer(obj, view, (writable ? PyBUF_WRITABLE : 0) | PyBUF_FORMAT | PyBUF_C_CONTIGUOUS) != 0) return 0;
    if (view->format[0] != format || view->format[1] != 0 || view->len != count * view->itemsize) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s: expected %zd C-contiguous items of type '%c'", what, count, format);
        return 0;
    }
    return 1;
}

static PyObject *binding_solve_batch(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    Py_buffer poses, solutions, counts;
    long total;
    (void)self;
    if (nargs != 6) {
        PyErr_SetString(PyExc_TypeError, "solve_batch(poses, count, flags, solutions, capacity, counts)");
        return NULL;
    }
    const Py_ssize_t count = PyLong_AsSsize_t(args[1]);
    const int flags = PyLong_AsLong(args[2]), capacity = PyLong_AsLong(args[4]);
    if (PyErr_Occurred()) return NULL;
    if (count < 0 || capacity < 0) {
        PyErr_SetString(PyExc_ValueError, "count and capacity: at least 0");
        return NULL;
    }
    if (!binding_array(args[0], &poses, 0, 'd', count * 16 * TARGETS, "poses")) return NULL;
    if (!binding_array(args[3], &solutions, 1, 'd', count * capacity * DOF, "solutions")) {
        PyBuffer_Release(&poses);
        return NULL;
    }
    if (!binding_array(args[5], &counts, 1, 'i', count, "counts")) {
        PyBuffer_Release(&poses);
        PyBuffer_Release(&solutions);
        return NULL;
    }
    Py_BEGIN_ALLOW_THREADS
    total = IK_SOLVE_BATCH((const double *)poses.buf, (long)count, flags, (double *)solutions.buf, capacity, (int *)counts.buf, 0);
    Py_END_ALLOW_THREADS
    PyBuffer_Release(&poses);
    PyBuffer_Release(&solutions);
    PyBuffer_Release(&counts);
    return PyLong_FromLong(total);
}

static PyObject *binding_fk(PyObject *self, PyObject *q_obj)
{
    double q[DOF], pose[16 * TARGETS];
    PyObject *entries;
    (void)self;
    if (!binding_numbers(q_obj, DOF, q)) {
        PyErr_Format(PyExc_ValueError, "q: expected a list of %d numbers", DOF);
        return NULL;
    }
    IK_FK(q, pose);
    entries = PyList_New(16 * TARGETS);
    if (!entries) return NULL;
    for (int k = 0; k < 16 * TARGETS; ++k) {
        PyObject *v = PyFloat_FromDouble(pose[k]);
        if (!v) {
            Py_DECREF(entries);
            return NULL;
        }
        PyList_SET_ITEM(entries, k, v);
    }
    return entries;
}

#ifdef IK_BRANCH
/* branch(pose, free or None, q) -> the branch code of q at the pose (IK_BRANCH), -1 for none; None
 * where the pose is not read. */
static PyObject *binding_branch(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    double pose[16 * TARGETS], q[DOF], free[DOF + 1];
    (void)self;
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "branch(pose, free, q)");
        return NULL;
    }
    if (!binding_numbers(args[2], DOF, q)) {
        PyErr_SetString(PyExc_ValueError, "q: expected a list of joint values");
        return NULL;
    }
#ifdef IK_FREE_COUNT
    if (args[1] != Py_None && !binding_numbers(args[1], IK_FREE_COUNT, free)) {
        PyErr_SetString(PyExc_ValueError, "free: expected a list of the free joints' values");
        return NULL;
    }
#endif
    if (!binding_pose(args[0], pose)) Py_RETURN_NONE;
    return PyLong_FromLong(IK_BRANCH(pose, args[1] == Py_None ? 0 : free, q));
}
#endif

static PyMethodDef binding_methods[] = {
    {"solve", (PyCFunction)(void (*)(void))binding_solve, METH_FASTCALL | METH_KEYWORDS,
     "solve(pose, *, all_turns=False, ignore_limits=False) -> every solution, an (n, DOF) array"},
    {"set_fallback", binding_set_fallback, METH_O, "set_fallback(f): f(pose, flags, seed, free) where the pose is not read, or with seed= or free="},
    {"solve_ex", (PyCFunction)(void (*)(void))binding_solve_ex, METH_FASTCALL,
     "solve_ex(pose, flags, capacity) -> (solutions, status, singular, free_mask, representative) or None"},
#ifdef IK_SOLVE_FREE
    {"solve_free", (PyCFunction)(void (*)(void))binding_solve_free, METH_FASTCALL,
     "solve_free(pose, free, flags, capacity) -> as solve_ex, a redundant arm's free joints at free"},
    {"solve_near", (PyCFunction)(void (*)(void))binding_solve_near, METH_FASTCALL,
     "solve_near(pose, seed, weights, flags, capacity) -> as solve_ex, nearest the seed first, over the free joint"},
#endif
#ifdef IK_BRANCH
    {"branch", (PyCFunction)(void (*)(void))binding_branch, METH_FASTCALL,
     "branch(pose, free, q) -> the branch code of q at the pose (-1: none), or None"},
#endif
#ifdef IK_SOLVE_SEEDED
    {"solve_seeded", (PyCFunction)(void (*)(void))binding_solve_seeded, METH_FASTCALL,
     "solve_seeded(pose, seed, restarts, flags, capacity) -> (solutions, status, free_mask) or None"},
#endif
    {"solve_batch", (PyCFunction)(void (*)(void))binding_solve_batch, METH_FASTCALL,
     "solve_batch(poses, count, flags, solutions, capacity, counts) -> total"},
    {"fk", (PyCFunction)binding_fk, METH_O, "fk(q) -> the task frames' pose entries"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef binding_module = {PyModuleDef_HEAD_INIT, IK_MODULE, NULL, -1, binding_methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC IK_MODULE_INIT(void)
{
#ifdef IK_NUMPY
    import_array();
#endif
    return PyModule_Create(&binding_module);
}
