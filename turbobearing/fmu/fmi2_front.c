/* FMI 2.0 front of a turbobearing FMU: the binary a host loads (binaries/linux64/<id>.so).
 *
 * It forwards every call to pythonfmu's binary, shipped beside it as <id>.pythonfmu.so, and adds what
 * pythonfmu 0.7 lacks for hosts that are not Python:
 *
 * - status: pythonfmu returns fmi2OK from every call that does not raise (and fmi2Fatal, with the
 *   instance's Python objects already released, from one that raises). The slave never raises; it
 *   reports the status a call must return with turbobearing_report() while the call runs (same thread),
 *   and this front returns the worse of the two, logging the message through the host's logger always
 *   (like the Reference FMUs, errors are logged even with loggingOn = false). An instance whose
 *   __init__ failed is freed and fmi2Instantiate returns NULL.
 * - a fatal inner status makes the instance dead: later calls return fmi2Error without entering Python,
 *   fmi2FreeInstance leaks it (freeing it again would release its Python objects twice).
 * - arguments are checked before Python sees them (NULL component, NULL arrays).
 * - libpython: pythonfmu's binary does not link it; a host that is not Python would need LD_PRELOAD.
 *   Loaded here with RTLD_GLOBAL unless the process already has a Python (the path is the builder's,
 *   TB_LIBPYTHON, then the soname through the loader's search path), and initialised here (without
 *   signal handlers), never finalised: see load_inner.
 * - exit: pythonfmu's global interpreter handle is destroyed by the C++ static destructors and then
 *   assigned to by its ELF destructor (heap corruption at exit in some runs). An atexit handler
 *   registered after the inner library was loaded runs before those destructors and empties it first.
 *   This library is linked -z nodelete so that the handler stays valid.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef TB_LIBPYTHON
#define TB_LIBPYTHON ""
#endif
#ifndef TB_LIBPYTHON_SONAME
#define TB_LIBPYTHON_SONAME ""
#endif

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#define EXPORT __attribute__((visibility("default")))

/* ---------------------------------------------------------------- the inner (pythonfmu) library */
static struct {
    fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                 fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String[]);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
    fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Integer[]);
    fmi2Status (*GetBoolean)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Boolean[]);
    fmi2Status (*GetString)(fmi2Component, const fmi2ValueReference[], size_t, fmi2String[]);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
    fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[]);
    fmi2Status (*SetBoolean)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Boolean[]);
    fmi2Status (*SetString)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2String[]);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate *);
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*GetStatus)(fmi2Component, const fmi2StatusKind, fmi2Status *);
    fmi2Status (*GetRealStatus)(fmi2Component, const fmi2StatusKind, fmi2Real *);
    fmi2Status (*GetIntegerStatus)(fmi2Component, const fmi2StatusKind, fmi2Integer *);
    fmi2Status (*GetBooleanStatus)(fmi2Component, const fmi2StatusKind, fmi2Boolean *);
    fmi2Status (*GetStringStatus)(fmi2Component, const fmi2StatusKind, fmi2String *);
    void (*Finalize)(void);
} inner;

static pthread_mutex_t load_lock = PTHREAD_MUTEX_INITIALIZER;
static int loaded = 0;            /* 1: inner library ready; -1: loading failed */
static char load_error[1024] = "";

static void at_exit(void)
{
    if (inner.Finalize)
        inner.Finalize();
}

static void *need(void *lib, const char *name)
{
    void *p = dlsym(lib, name);
    if (!p && !load_error[0])
        snprintf(load_error, sizeof load_error, "pythonfmu binary lacks %s", name);
    return p;
}

static int load_inner(void)
{
    pthread_mutex_lock(&load_lock);
    if (loaded == 0) {
        loaded = -1;
        Dl_info info;
        char path[4096];
        if (!dladdr((void *)&load_inner, &info) || !info.dli_fname) {
            snprintf(load_error, sizeof load_error, "cannot locate this FMU binary (dladdr failed)");
            goto done;
        }
        size_t n = strlen(info.dli_fname);
        if (n < 3 || n + 16 > sizeof path || strcmp(info.dli_fname + n - 3, ".so") != 0) {
            snprintf(load_error, sizeof load_error, "unexpected FMU binary path %s", info.dli_fname);
            goto done;
        }
        memcpy(path, info.dli_fname, n - 3);
        strcpy(path + n - 3, ".pythonfmu.so");
        void *py = RTLD_DEFAULT;
        if (!dlsym(RTLD_DEFAULT, "Py_IsInitialized")) {
            py = NULL;
            if (TB_LIBPYTHON[0])
                py = dlopen(TB_LIBPYTHON, RTLD_NOW | RTLD_GLOBAL);
            if (!py && TB_LIBPYTHON_SONAME[0])
                py = dlopen(TB_LIBPYTHON_SONAME, RTLD_NOW | RTLD_GLOBAL);
            if (!py) {
                snprintf(load_error, sizeof load_error, "cannot load the Python library (%s or %s): %s",
                         TB_LIBPYTHON, TB_LIBPYTHON_SONAME, dlerror());
                goto done;
            }
        }
        int (*is_initialized)(void) = (int (*)(void))dlsym(py, "Py_IsInitialized");
        void (*initialize)(int) = (void (*)(int))dlsym(py, "Py_InitializeEx");
        void *(*save_thread)(void) = (void *(*)(void))dlsym(py, "PyEval_SaveThread");
        if (!is_initialized || !initialize || !save_thread) {
            snprintf(load_error, sizeof load_error, "the Python library lacks Py_InitializeEx");
            goto done;
        }
        if (!is_initialized()) {
            /* the interpreter is ours, not pythonfmu's: pythonfmu would finalise it at exit, and
             * Py_Finalize with numpy, scipy and numba loaded corrupts the heap in some runs. A process
             * that exits needs no finalisation. No signal handlers: the host owns the signals. */
            initialize(0);
            save_thread();
        }
        void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
        if (!lib) {
            snprintf(load_error, sizeof load_error, "cannot load %s: %s", path, dlerror());
            goto done;
        }
#define LOAD(f) *(void **)(&inner.f) = need(lib, "fmi2" #f)
        LOAD(Instantiate); LOAD(FreeInstance); LOAD(SetDebugLogging); LOAD(SetupExperiment);
        LOAD(EnterInitializationMode); LOAD(ExitInitializationMode); LOAD(Terminate); LOAD(Reset);
        LOAD(GetReal); LOAD(GetInteger); LOAD(GetBoolean); LOAD(GetString);
        LOAD(SetReal); LOAD(SetInteger); LOAD(SetBoolean); LOAD(SetString);
        LOAD(GetFMUstate); LOAD(SetFMUstate); LOAD(FreeFMUstate); LOAD(SerializedFMUstateSize);
        LOAD(SerializeFMUstate); LOAD(DeSerializeFMUstate); LOAD(DoStep); LOAD(GetStatus);
        LOAD(GetRealStatus); LOAD(GetIntegerStatus); LOAD(GetBooleanStatus); LOAD(GetStringStatus);
#undef LOAD
        *(void **)(&inner.Finalize) = need(lib, "finalizePythonInterpreter");
        if (load_error[0])
            goto done;
        atexit(at_exit);
        loaded = 1;
    }
done:
    pthread_mutex_unlock(&load_lock);
    return loaded == 1;
}

EXPORT void finalizePythonInterpreter(void)
{
    if (loaded == 1)
        inner.Finalize();
}

/* ---------------------------------------------------------------- status reported by the slave */
static __thread int pending;
static __thread char pending_msg[4096];

/* Called by the slave (ctypes) during a call: that call returns at least ``status``; ``message`` (may
 * be NULL) is logged with it. */
EXPORT void turbobearing_report(int status, const char *message)
{
    if (status > pending)
        pending = status;
    if (message && message[0])
        snprintf(pending_msg, sizeof pending_msg, "%s", message);
}

/* ---------------------------------------------------------------- instances */
typedef struct {
    fmi2Component inner;
    fmi2CallbackFunctions cb;
    char *name;
    int dead;
} Front;

static void log_to(const fmi2CallbackFunctions *cb, const char *name, fmi2Status s, const char *message)
{
    if (!cb || !cb->logger)
        return;
    const char *cat = s == fmi2Warning ? "logStatusWarning" : s == fmi2Discard ? "logStatusDiscard"
                    : s == fmi2Error ? "logStatusError" : s == fmi2Fatal ? "logStatusFatal" : "logAll";
    cb->logger(cb->componentEnvironment, name ? name : "", s, cat, message);
}

static fmi2Status finish(Front *f, fmi2Status st, const char *what)
{
    if (st == fmi2Fatal) {
        /* only if a Python exception escaped the slave: its objects are gone, keep Python out of it */
        f->dead = 1;
        char msg[256];
        snprintf(msg, sizeof msg, "%s: internal error in the slave; the instance is unusable", what);
        log_to(&f->cb, f->name, fmi2Fatal, msg);
        return fmi2Fatal;
    }
    if (pending > (int)st)
        st = (fmi2Status)pending;
    if (pending_msg[0])
        log_to(&f->cb, f->name, st > fmi2OK ? st : fmi2Warning, pending_msg);
    return st;
}

static fmi2Status refuse(Front *f, const char *what, const char *why)
{
    char msg[512];
    snprintf(msg, sizeof msg, "%s: %s", what, why);
    log_to(f ? &f->cb : NULL, f ? f->name : "", fmi2Error, msg);
    return fmi2Error;
}

#define BEGIN(what)                                                                 \
    Front *f = (Front *)c;                                                          \
    if (!f) return fmi2Error;                                                       \
    if (f->dead) return refuse(f, what, "the instance failed fatally before");      \
    pending = fmi2OK;                                                               \
    pending_msg[0] = 0;
#define NEED(p, what) if (!(p)) return refuse(f, what, #p " is NULL");
#define NEED_ARRAYS(what) if (nvr > 0 && (!vr || !value)) return refuse(f, what, "vr or value is NULL");

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                     fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                                     fmi2Boolean visible, fmi2Boolean loggingOn)
{
    if (!instanceName || !fmuGUID || !fmuResourceLocation || !functions) {
        log_to(functions, instanceName, fmi2Error, "fmi2Instantiate: an argument is NULL");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        log_to(functions, instanceName, fmi2Error, "fmi2Instantiate: this FMU supports co-simulation only");
        return NULL;
    }
    if (!load_inner()) {
        char msg[1200];
        snprintf(msg, sizeof msg, "fmi2Instantiate: %s", load_error);
        log_to(functions, instanceName, fmi2Error, msg);
        return NULL;
    }
    pending = fmi2OK;
    pending_msg[0] = 0;
    fmi2Component in = inner.Instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions,
                                         visible, loggingOn);
    if (!in || pending >= fmi2Error) {
        log_to(functions, instanceName, fmi2Error, pending_msg[0] ? pending_msg : "fmi2Instantiate failed");
        if (in)
            inner.FreeInstance(in);
        return NULL;
    }
    Front *f = calloc(1, sizeof *f);
    if (!f) {
        inner.FreeInstance(in);
        return NULL;
    }
    f->inner = in;
    f->cb = *functions;
    f->name = strdup(instanceName);
    return f;
}

EXPORT void fmi2FreeInstance(fmi2Component c)
{
    Front *f = (Front *)c;
    if (!f)
        return;
    if (!f->dead)
        inner.FreeInstance(f->inner);
    free(f->name);
    free(f);
}

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t n, const fmi2String cats[])
{
    BEGIN("fmi2SetDebugLogging");
    if (n > 0 && !cats) return refuse(f, "fmi2SetDebugLogging", "categories is NULL");
    return finish(f, inner.SetDebugLogging(f->inner, loggingOn, n, cats), "fmi2SetDebugLogging");
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDefined, fmi2Real tol, fmi2Real start,
                                      fmi2Boolean stopDefined, fmi2Real stop)
{
    BEGIN("fmi2SetupExperiment");
    return finish(f, inner.SetupExperiment(f->inner, tolDefined, tol, start, stopDefined, stop), "fmi2SetupExperiment");
}

#define SIMPLE(name)                                                   \
    EXPORT fmi2Status fmi2##name(fmi2Component c)                      \
    {                                                                  \
        BEGIN("fmi2" #name);                                           \
        return finish(f, inner.name(f->inner), "fmi2" #name);          \
    }
SIMPLE(EnterInitializationMode)
SIMPLE(ExitInitializationMode)
SIMPLE(Terminate)
SIMPLE(Reset)

#define ACCESS(name, T)                                                                     \
    EXPORT fmi2Status fmi2##name(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, T value[]) \
    {                                                                                       \
        BEGIN("fmi2" #name);                                                                \
        NEED_ARRAYS("fmi2" #name);                                                          \
        if (nvr == 0) return fmi2OK;                                                        \
        return finish(f, inner.name(f->inner, vr, nvr, value), "fmi2" #name);               \
    }
ACCESS(GetReal, fmi2Real)
ACCESS(GetInteger, fmi2Integer)
ACCESS(GetBoolean, fmi2Boolean)
ACCESS(GetString, fmi2String)
ACCESS(SetReal, const fmi2Real)
ACCESS(SetInteger, const fmi2Integer)
ACCESS(SetBoolean, const fmi2Boolean)
ACCESS(SetString, const fmi2String)

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    BEGIN("fmi2GetFMUstate");
    NEED(state, "fmi2GetFMUstate");
    return finish(f, inner.GetFMUstate(f->inner, state), "fmi2GetFMUstate");
}

EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state)
{
    BEGIN("fmi2SetFMUstate");
    NEED(state, "fmi2SetFMUstate");
    return finish(f, inner.SetFMUstate(f->inner, state), "fmi2SetFMUstate");
}

EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state)
{
    BEGIN("fmi2FreeFMUstate");
    if (!state || !*state) return fmi2OK;
    fmi2Status st = finish(f, inner.FreeFMUstate(f->inner, state), "fmi2FreeFMUstate");
    *state = NULL;
    return st;
}

EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    BEGIN("fmi2SerializedFMUstateSize");
    NEED(state, "fmi2SerializedFMUstateSize");
    NEED(size, "fmi2SerializedFMUstateSize");
    return finish(f, inner.SerializedFMUstateSize(f->inner, state, size), "fmi2SerializedFMUstateSize");
}

EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
{
    BEGIN("fmi2SerializeFMUstate");
    NEED(state, "fmi2SerializeFMUstate");
    if (size > 0 && !bytes) return refuse(f, "fmi2SerializeFMUstate", "bytes is NULL");
    /* pythonfmu copies as many bytes as the state has, whatever ``size`` says */
    size_t need_size = 0;
    fmi2Status st = finish(f, inner.SerializedFMUstateSize(f->inner, state, &need_size), "fmi2SerializeFMUstate");
    if (st >= fmi2Error) return st;
    if (need_size > size) return refuse(f, "fmi2SerializeFMUstate", "size is smaller than fmi2SerializedFMUstateSize");
    pending = fmi2OK;
    pending_msg[0] = 0;
    return finish(f, inner.SerializeFMUstate(f->inner, state, bytes, need_size), "fmi2SerializeFMUstate");
}

EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
{
    BEGIN("fmi2DeSerializeFMUstate");
    NEED(state, "fmi2DeSerializeFMUstate");
    if (size > 0 && !bytes) return refuse(f, "fmi2DeSerializeFMUstate", "bytes is NULL");
    return finish(f, inner.DeSerializeFMUstate(f->inner, bytes, size, state), "fmi2DeSerializeFMUstate");
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior)
{
    BEGIN("fmi2DoStep");
    return finish(f, inner.DoStep(f->inner, t, h, noSetPrior), "fmi2DoStep");
}

EXPORT fmi2Status fmi2CancelStep(fmi2Component c)
{
    BEGIN("fmi2CancelStep");
    return refuse(f, "fmi2CancelStep", "not supported (doStep is synchronous)");
}

#define STATUS(name, T)                                                                     \
    EXPORT fmi2Status fmi2##name(fmi2Component c, const fmi2StatusKind s, T *value)         \
    {                                                                                       \
        BEGIN("fmi2" #name);                                                                \
        NEED(value, "fmi2" #name);                                                          \
        return finish(f, inner.name(f->inner, s, value), "fmi2" #name);                     \
    }
STATUS(GetStatus, fmi2Status)
STATUS(GetRealStatus, fmi2Real)
STATUS(GetIntegerStatus, fmi2Integer)
STATUS(GetBooleanStatus, fmi2Boolean)
STATUS(GetStringStatus, fmi2String)

EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                               const fmi2ValueReference z[], size_t nz, const fmi2Real dv[],
                                               fmi2Real dz[])
{
    BEGIN("fmi2GetDirectionalDerivative");
    return refuse(f, "fmi2GetDirectionalDerivative", "not supported");
}

EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                              const fmi2Integer order[], const fmi2Real value[])
{
    BEGIN("fmi2SetRealInputDerivatives");
    return refuse(f, "fmi2SetRealInputDerivatives", "not supported");
}

EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                               const fmi2Integer order[], fmi2Real value[])
{
    BEGIN("fmi2GetRealOutputDerivatives");
    return refuse(f, "fmi2GetRealOutputDerivatives", "not supported");
}
