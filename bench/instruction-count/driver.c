/* Calls one exported function of libinstruction_count.so K times on fixed inputs, for
 * executed.py, which counts the instructions qemu executes (executed.sh). Every function is
 * called as f(a, b, 0.3f, c): under the aarch64 procedure call standard and x86-64's System V
 * ABI its pointers are the first pointer arguments in order and 0.3 its float argument (slerp's
 * t, the rotation's angle). */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void (*op)(void *, void *, float, void *);
static void nop(void *a, void *b, float t, void *c) { (void)a; (void)b; (void)t; (void)c; }

static float a[32] __attribute__((aligned(16))), b[32] __attribute__((aligned(16))), c[64] __attribute__((aligned(16)));

/* The rotation by `deg` degrees about (x, y, z), column-major into m with column stride s. */
static void rotation(float *m, int s, double deg, double x, double y, double z) {
    double n = sqrt(x * x + y * y + z * z), t = deg * M_PI / 180, cs = cos(t), sn = sin(t), u[3] = {x / n, y / n, z / n};
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++) {
            double e = (1 - cs) * u[i] * u[j] + (i == j ? cs : 0);
            int k = 3 - i - j; /* the third index, for the cross-product term */
            if (i != j) e += ((i + 1) % 3 == j ? -1 : 1) * sn * u[k];
            m[j * s + i] = (float)e;
        }
}

/* An affine map (rotation and translation (1, 2, 3)) as a column-major 4×4, and after it, where
 * `with_inverse`, its inverse (frames3d's Transform). */
static void affine(float *m, int with_inverse) {
    memset(m, 0, 16 * sizeof(float));
    rotation(m, 4, 45, 1, 2, 3);
    m[12] = 1, m[13] = 2, m[14] = 3, m[15] = 1;
    if (!with_inverse) return;
    float *v = m + 16;
    memset(v, 0, 16 * sizeof(float));
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++) v[j * 4 + i] = m[i * 4 + j];
    for (int i = 0; i < 3; i++) v[12 + i] = -(v[i] * 1 + v[4 + i] * 2 + v[8 + i] * 3);
    v[15] = 1;
}

static void fill(float *m, const char *kind) {
    static const float gen3[9] = {0.8f, -0.3f, 0.5f, 0.2f, 1.1f, -0.7f, -0.4f, 0.6f, 0.9f};
    static const float gen4[16] = {0.8f, -0.3f, 0.5f, 0.1f, 0.2f, 1.1f, -0.7f, -0.2f, -0.4f, 0.6f, 0.9f, 0.3f, 1, 2, 3, 1.2f};
    if (!strcmp(kind, "vec")) memcpy(m, (float[]){1, 2, 3, 3}, 16);
    else if (!strcmp(kind, "axis")) memcpy(m, (float[]){1, 2, 3, 3}, 16);
    else if (!strcmp(kind, "quat")) {
        double n = sqrt(14), h = 22.5 * M_PI / 180;
        memcpy(m, (float[]){(float)(sin(h) / n), (float)(2 * sin(h) / n), (float)(3 * sin(h) / n), (float)cos(h)}, 16);
    } else if (!strcmp(kind, "mat3rot")) rotation(m, 3, 45, 1, 2, 3);
    else if (!strcmp(kind, "mat3thin")) { /* the rotation of diag(1, 0.05, 0.05): the accuracy test's second part */
        rotation(m, 3, 45, 1, 2, 3);
        for (int i = 3; i < 9; i++) m[i] *= 0.05f;
    } else if (!strcmp(kind, "affinethin")) {
        affine(m, 0);
        for (int i = 4; i < 12; i++) m[i] *= 0.05f;
    }
    else if (!strcmp(kind, "mat3gen")) memcpy(m, gen3, sizeof gen3);
    else if (!strcmp(kind, "mat4gen")) memcpy(m, gen4, sizeof gen4);
    else if (!strcmp(kind, "affine")) affine(m, 0);
    else if (!strcmp(kind, "transform")) affine(m, 1);
    else { fprintf(stderr, "unknown input kind %s\n", kind); exit(2); }
}

int main(int argc, char **argv) {
    if (argc != 5) { fprintf(stderr, "usage: driver LIB FUNCTION|- K KIND\n"); return 2; }
    void *lib = dlopen(argv[1], RTLD_NOW);
    op f = strcmp(argv[2], "-") ? (op)dlsym(lib, argv[2]) : nop;
    if (!lib || !f) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    fill(a, argv[4]);
    fill(b, argv[4]);
    if (!strcmp(argv[4], "quat")) { /* a second rotation: 30° about (-2, 1, 0.5) */
        double n = sqrt(5.25), h = 15 * M_PI / 180;
        memcpy(b, (float[]){(float)(-2 * sin(h) / n), (float)(sin(h) / n), (float)(0.5 * sin(h) / n), (float)cos(h)}, 16);
    }
    if (!strcmp(argv[4], "vec") || !strcmp(argv[4], "axis")) memcpy(b, (float[]){4, -5, 6, 6}, 16);
    for (int i = atoi(argv[3]); i > 0; i--) f(a, b, 0.3f, c);
    printf("%g %g\n", b[0], c[0]); /* a unary function writes into b */
    return 0;
}
