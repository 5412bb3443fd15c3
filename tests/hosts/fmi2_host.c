/* A minimal FMI 2.0 co-simulation host in C, for the tests: it loads FMU binaries with dlopen (no
 * Python, no LD_PRELOAD) and runs the commands read from stdin, one per line, printing one line per
 * command ("K cmd status values...") and one per log message ("LOG status message").
 *
 *   load K BINARY RESOURCE_URI GUID    K inst NAME LOGGING         K setup T     K enter   K exit
 *   K setr VR V [VR V ...]             K seti VR V                 K getr VR...  K geti VR...
 *   K getb VR                          K step T H                  K gets SLOT   K sets SLOT
 *   K frees SLOT                       K ser SLOT                  K deser SLOT  K deserbad SLOT
 *   K term                             K reset                     K free
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *Comp;
typedef void *State;
typedef unsigned int VR;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, int);
    void *env;
} Callbacks;

#define N 8
static void *lib[N];
static Comp comp[N];
static char res[N][4096], guid[N][256];
static State state[N][16]; /* per instance */
static char *blob[N][16];
static size_t blob_len[N][16];

static void logger(void *env, const char *name, int status, const char *category, const char *message, ...)
{
    char buf[8192];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    for (char *p = buf; *p; p++)
        if (*p == '\n') *p = ' ';
    printf("LOG %d %s: %s\n", status, name, buf);
    fflush(stdout);
}

static Callbacks cb = {logger, calloc, free, NULL, NULL};

static void *fn(int k, const char *name)
{
    void *p = dlsym(lib[k], name);
    if (!p) {
        printf("missing %s\n", name);
        exit(3);
    }
    return p;
}

int main(void)
{
    char line[1 << 16];
    setvbuf(stdout, NULL, _IOLBF, 0);
    while (fgets(line, sizeof line, stdin)) {
        char *save = NULL, *tok[4096];
        int n = 0;
        for (char *t = strtok_r(line, " \t\n", &save); t && n < 4096; t = strtok_r(NULL, " \t\n", &save))
            tok[n++] = t;
        if (n == 0) continue;
        if (!strcmp(tok[0], "load")) {
            int k = atoi(tok[1]);
            lib[k] = dlopen(tok[2], RTLD_NOW | RTLD_LOCAL);
            if (!lib[k]) { printf("%d load failed %s\n", k, dlerror()); return 4; }
            snprintf(res[k], sizeof res[k], "%s", tok[3]);
            snprintf(guid[k], sizeof guid[k], "%s", tok[4]);
            printf("%d load 0\n", k);
            continue;
        }
        int k = atoi(tok[0]);
        const char *cmd = tok[1];
        int st = 0;
        char head[64];
        snprintf(head, sizeof head, "%d %s", k, cmd);
        if (!strcmp(cmd, "inst")) {
            Comp (*f)(const char *, int, const char *, const char *, const Callbacks *, int, int) = fn(k, "fmi2Instantiate");
            comp[k] = f(tok[2], 1, guid[k], res[k], &cb, 0, atoi(tok[3]));
            st = comp[k] ? 0 : 3;
        } else if (!strcmp(cmd, "setup")) {
            int (*f)(Comp, int, double, double, int, double) = fn(k, "fmi2SetupExperiment");
            st = f(comp[k], 0, 0.0, atof(tok[2]), 0, 0.0);
        } else if (!strcmp(cmd, "enter")) {
            int (*f)(Comp) = fn(k, "fmi2EnterInitializationMode");
            st = f(comp[k]);
        } else if (!strcmp(cmd, "exit")) {
            int (*f)(Comp) = fn(k, "fmi2ExitInitializationMode");
            st = f(comp[k]);
        } else if (!strcmp(cmd, "term")) {
            int (*f)(Comp) = fn(k, "fmi2Terminate");
            st = f(comp[k]);
        } else if (!strcmp(cmd, "reset")) {
            int (*f)(Comp) = fn(k, "fmi2Reset");
            st = f(comp[k]);
        } else if (!strcmp(cmd, "free")) {
            void (*f)(Comp) = fn(k, "fmi2FreeInstance");
            f(comp[k]);
            comp[k] = NULL;
        } else if (!strcmp(cmd, "setr") || !strcmp(cmd, "seti")) {
            int m = (n - 2) / 2;
            VR vr[2048];
            double dv[2048];
            int iv[2048];
            for (int i = 0; i < m; i++) {
                vr[i] = (VR)strtoul(tok[2 + 2 * i], NULL, 10);
                dv[i] = strtod(tok[3 + 2 * i], NULL);
                iv[i] = atoi(tok[3 + 2 * i]);
            }
            if (cmd[3] == 'r') {
                int (*f)(Comp, const VR *, size_t, const double *) = fn(k, "fmi2SetReal");
                st = f(comp[k], vr, m, dv);
            } else {
                int (*f)(Comp, const VR *, size_t, const int *) = fn(k, "fmi2SetInteger");
                st = f(comp[k], vr, m, iv);
            }
        } else if (!strcmp(cmd, "getr") || !strcmp(cmd, "geti") || !strcmp(cmd, "getb")) {
            int m = n - 2;
            VR vr[4096];
            double dv[4096];
            int iv[4096];
            for (int i = 0; i < m; i++) vr[i] = (VR)strtoul(tok[2 + i], NULL, 10);
            if (cmd[3] == 'r') {
                int (*f)(Comp, const VR *, size_t, double *) = fn(k, "fmi2GetReal");
                st = f(comp[k], vr, m, dv);
            } else {
                int (*f)(Comp, const VR *, size_t, int *) = fn(k, cmd[3] == 'i' ? "fmi2GetInteger" : "fmi2GetBoolean");
                st = f(comp[k], vr, m, iv);
                for (int i = 0; i < m; i++) dv[i] = iv[i];
            }
            printf("%s %d", head, st);
            for (int i = 0; i < m; i++) printf(" %.17g", dv[i]);
            printf("\n");
            continue;
        } else if (!strcmp(cmd, "step")) {
            int (*f)(Comp, double, double, int) = fn(k, "fmi2DoStep");
            st = f(comp[k], strtod(tok[2], NULL), strtod(tok[3], NULL), 1);
        } else if (!strcmp(cmd, "gets")) {
            int (*f)(Comp, State *) = fn(k, "fmi2GetFMUstate");
            st = f(comp[k], &state[k][atoi(tok[2])]);
        } else if (!strcmp(cmd, "sets")) {
            int (*f)(Comp, State) = fn(k, "fmi2SetFMUstate");
            st = f(comp[k], state[k][atoi(tok[2])]);
        } else if (!strcmp(cmd, "frees")) {
            int (*f)(Comp, State *) = fn(k, "fmi2FreeFMUstate");
            st = f(comp[k], &state[k][atoi(tok[2])]);
        } else if (!strcmp(cmd, "ser")) {
            int s = atoi(tok[2]);
            int (*fs)(Comp, State, size_t *) = fn(k, "fmi2SerializedFMUstateSize");
            int (*f)(Comp, State, char *, size_t) = fn(k, "fmi2SerializeFMUstate");
            st = fs(comp[k], state[k][s], &blob_len[k][s]);
            if (st < 3) {
                free(blob[k][s]);
                blob[k][s] = malloc(blob_len[k][s] + 1);
                st = f(comp[k], state[k][s], blob[k][s], blob_len[k][s]);
            }
        } else if (!strcmp(cmd, "deser") || !strcmp(cmd, "deserbad")) {
            int s = atoi(tok[2]);
            int (*f)(Comp, const char *, size_t, State *) = fn(k, "fmi2DeSerializeFMUstate");
            if (cmd[5] == 'b')
                st = f(comp[k], "\x01\x02 not a state", 15, &state[k][s]);
            else
                st = f(comp[k], blob[k][s], blob_len[k][s], &state[k][s]);
        } else {
            printf("%s unknown\n", head);
            return 2;
        }
        printf("%s %d\n", head, st);
    }
    return 0;
}
