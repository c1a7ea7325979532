/*
 * gl_replay: the oracle for frames' `gl` module.
 *
 * Reads the script language of `frames gl` on standard input and runs it against a real
 * OpenGL (Mesa, through OSMesa: no display needed) with the real gl and glu calls, printing
 * in exactly the format `frames gl` prints, so that the two outputs can be compared byte
 * for byte.  Numbers are printed as Rust's `{}` prints an f32: the shortest decimal that reads
 * back to the same float, without an exponent.
 *
 * Build: cc -O2 -o gl_replay gl_replay.c -lOSMesa -lGLU -lm   (see build.sh)
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GL_MATRIX0_ARB
#define GL_MATRIX0_ARB 0x88C0
#endif
#ifndef GL_CURRENT_MATRIX_ARB
#define GL_CURRENT_MATRIX_ARB 0x8641
#endif
#ifndef GL_CURRENT_MATRIX_STACK_DEPTH_ARB
#define GL_CURRENT_MATRIX_STACK_DEPTH_ARB 0x8640
#endif
#ifndef GL_MAX_PROGRAM_MATRIX_STACK_DEPTH_ARB
#define GL_MAX_PROGRAM_MATRIX_STACK_DEPTH_ARB 0x862E
#endif

static OSMesaContext ctx;
static unsigned char pixels[4 * 4 * 4];

static void fresh_context(void)
{
    if (ctx)
        OSMesaDestroyContext(ctx);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 4, 4)) {
        fprintf(stderr, "gl_replay: cannot create an OSMesa context\n");
        exit(3);
    }
}

/* ---- printing floats like Rust's `{}` ---------------------------------------------------- */

/* The n leading significant digits of v (> 0, finite), rounded to nearest with ties away
 * from zero, as Rust's shortest formatting rounds its last digit; returns the decimal
 * exponent e such that v ≈ 0.d1d2…dn × 10^e. glibc prints the exact binary value for a
 * large precision, so the decision is exact. */
static int digits_of(float v, int n, char *digits)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%.150e", (double)v);
    char all[200];
    int k = 0;
    char *p = buf;
    for (; *p && *p != 'e'; p++)
        if (isdigit((unsigned char)*p))
            all[k++] = *p;
    all[k] = 0;
    int e = atoi(p + 1) + 1;
    memcpy(digits, all, n);
    digits[n] = 0;
    if (all[n] >= '5') {
        int i = n - 1;
        while (i >= 0 && digits[i] == '9')
            digits[i--] = '0';
        if (i < 0) {
            digits[0] = '1';
            e++;
        } else {
            digits[i]++;
        }
    }
    return e;
}

static int reads_back(const char *digits, int e, float v)
{
    char buf[64];
    snprintf(buf, sizeof buf, "0.%se%d", digits, e);
    float r = strtof(buf, NULL);
    return memcmp(&r, &v, sizeof r) == 0;
}

/* Add `delta` (±1) to the last digit of an n-digit string; returns the new exponent, or
 * 1000 if the result has no n-digit form. */
static int bump(char *digits, int e, int delta)
{
    int n = (int)strlen(digits);
    int i = n - 1;
    if (delta > 0) {
        while (i >= 0 && digits[i] == '9')
            digits[i--] = '0';
        if (i < 0) { /* 99…9 + 1 = 100…0 */
            digits[0] = '1';
            return e + 1;
        }
        digits[i]++;
    } else {
        while (i >= 0 && digits[i] == '0')
            digits[i--] = '9';
        if (i < 0)
            return 1000;
        digits[i]--;
        if (digits[0] == '0') /* 10…0 − 1: a shorter string, tried before */
            return 1000;
    }
    return e;
}

static void format_f32(float v, char *out)
{
    if (isnan(v)) { strcpy(out, "NaN"); return; }
    if (isinf(v)) { strcpy(out, v < 0 ? "-inf" : "inf"); return; }
    char *o = out;
    if (signbit(v)) { *o++ = '-'; v = -v; }
    if (v == 0) { strcpy(o, "0"); return; }

    /* The shortest n whose nearest n-digit decimal reads back; where the rounding interval
     * is lopsided (at a power of two) the neighbour on the wide side may be the one. */
    char digits[32] = {0};
    int e = 0;
    for (int n = 1; n <= 9; n++) {
        char cand[32];
        int ce = digits_of(v, n, cand);
        if (reads_back(cand, ce, v)) {
            strcpy(digits, cand);
            e = ce;
            break;
        }
        int found = 0;
        for (int d = -1; d <= 1 && !found; d += 2) {
            char c[32];
            strcpy(c, cand);
            int cexp = bump(c, ce, d);
            if (cexp != 1000 && (int)strlen(c) == n && reads_back(c, cexp, v)) {
                strcpy(digits, c);
                e = cexp;
                found = 1;
            }
        }
        if (found)
            break;
    }
    /* Trailing zeros are not significant. */
    int n = (int)strlen(digits);
    while (n > 1 && digits[n - 1] == '0')
        digits[--n] = 0;
    if (e <= 0) {
        *o++ = '0';
        *o++ = '.';
        for (int i = 0; i < -e; i++)
            *o++ = '0';
        strcpy(o, digits);
    } else if (e < n) {
        memcpy(o, digits, e);
        o += e;
        *o++ = '.';
        strcpy(o, digits + e);
    } else {
        strcpy(o, digits);
        o += n;
        for (int i = 0; i < e - n; i++)
            *o++ = '0';
        *o = 0;
    }
}

/* ---- the script ------------------------------------------------------------------------- */

static const char *mode_name(GLint mode)
{
    static char buf[16];
    switch (mode) {
    case GL_MODELVIEW: return "modelview";
    case GL_PROJECTION: return "projection";
    case GL_TEXTURE: return "texture";
    }
    if (mode >= GL_MATRIX0_ARB && mode < GL_MATRIX0_ARB + 8) {
        snprintf(buf, sizeof buf, "matrix%d", mode - GL_MATRIX0_ARB);
        return buf;
    }
    return "unknown";
}

static const char *error_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    }
    return "GL_UNKNOWN_ERROR";
}

static void print_error(void)
{
    GLenum e = glGetError();
    printf("E 0x%04X %s\n", e, error_name(e));
}

static GLint current_mode(void)
{
    GLint mode = 0;
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    return mode;
}

static void print_matrix(void)
{
    GLint mode = current_mode();
    GLfloat m[16];
    switch (mode) {
    case GL_MODELVIEW: glGetFloatv(GL_MODELVIEW_MATRIX, m); break;
    case GL_PROJECTION: glGetFloatv(GL_PROJECTION_MATRIX, m); break;
    case GL_TEXTURE: glGetFloatv(GL_TEXTURE_MATRIX, m); break;
    default: glGetFloatv(GL_CURRENT_MATRIX_ARB, m); break;
    }
    printf("M %s", mode_name(mode));
    for (int i = 0; i < 16; i++) {
        char buf[64];
        format_f32(m[i], buf);
        printf(" %s", buf);
    }
    printf("\n");
    print_error();
}

static void print_depth(void)
{
    GLint mode = current_mode(), depth = 0, max = 0;
    switch (mode) {
    case GL_MODELVIEW:
        glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
        glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max);
        break;
    case GL_PROJECTION:
        glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
        glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max);
        break;
    case GL_TEXTURE:
        glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
        glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &max);
        break;
    default:
        glGetIntegerv(GL_CURRENT_MATRIX_STACK_DEPTH_ARB, &depth);
        glGetIntegerv(GL_MAX_PROGRAM_MATRIX_STACK_DEPTH_ARB, &max);
        break;
    }
    printf("D %s depth=%d max=%d\n", mode_name(mode), depth, max);
}

/* A number as Rust's `str::parse` reads it: decimal, optional sign and exponent, or
 * inf/infinity/nan in any case; no hex, no trailing garbage. */
static int parse_number(const char *tok, double *d, float *f)
{
    const char *p = tok;
    if (*p == '+' || *p == '-')
        p++;
    if (strcasecmp(p, "inf") && strcasecmp(p, "infinity") && strcasecmp(p, "nan")) {
        int digits = 0;
        for (const char *q = p; *q; q++) {
            if (isdigit((unsigned char)*q))
                digits++;
            else if (!strchr(".eE+-", *q))
                return 0;
        }
        if (!digits)
            return 0;
    }
    char *end;
    errno = 0;
    *d = strtod(tok, &end);
    if (*end)
        return 0;
    *f = strtof(tok, &end);
    return *end == 0;
}

static void fail(int line, const char *msg, const char *text)
{
    fflush(stdout);
    fprintf(stderr, "gl_replay: line %d: %s: %s\n", line, msg, text);
    exit(2);
}

int main(void)
{
    fresh_context();
    char line[8192];
    int lineno = 0;
    while (fgets(line, sizeof line, stdin)) {
        lineno++;
        char text[8192];
        strcpy(text, line);
        text[strcspn(text, "\r\n")] = 0;
        char *hash = strchr(line, '#');
        if (hash)
            *hash = 0;
        char *tok[32];
        int n = 0;
        for (char *t = strtok(line, " \t\r\n"); t && n < 32; t = strtok(NULL, " \t\r\n"))
            tok[n++] = t;
        if (n == 0)
            continue;
        const char *cmd = tok[0];
        double d[17];
        float f[17];
        int want = -1;
        if (!strcmp(cmd, "identity") || !strcmp(cmd, "push") || !strcmp(cmd, "pop") ||
            !strcmp(cmd, "print") || !strcmp(cmd, "error") || !strcmp(cmd, "depth") ||
            !strcmp(cmd, "reset")) want = 0;
        else if (!strcmp(cmd, "translate") || !strcmp(cmd, "translated") || !strcmp(cmd, "scale") ||
                 !strcmp(cmd, "scaled")) want = 3;
        else if (!strcmp(cmd, "rotate") || !strcmp(cmd, "rotated") || !strcmp(cmd, "perspective")) want = 4;
        else if (!strcmp(cmd, "frustum") || !strcmp(cmd, "ortho")) want = 6;
        else if (!strcmp(cmd, "lookat")) want = 9;
        else if (!strcmp(cmd, "mult") || !strcmp(cmd, "load") || !strcmp(cmd, "multd") ||
                 !strcmp(cmd, "loadd")) want = 16;
        else if (!strcmp(cmd, "mode")) {
            if (n != 2)
                fail(lineno, "mode takes one argument", text);
            const char *a = tok[1];
            long v;
            if (!strcmp(a, "modelview")) v = GL_MODELVIEW;
            else if (!strcmp(a, "projection")) v = GL_PROJECTION;
            else if (!strcmp(a, "texture")) v = GL_TEXTURE;
            else if (!strncmp(a, "matrix", 6) && a[6] >= '0' && a[6] <= '7' && !a[7]) v = GL_MATRIX0_ARB + (a[6] - '0');
            else {
                char *end;
                int hex = a[0] == '0' && (a[1] == 'x' || a[1] == 'X');
                if (!a[hex ? 2 : 0] || strchr(a, '-') || strchr(a, '+'))
                    fail(lineno, "not a matrix mode", text);
                errno = 0;
                unsigned long u = strtoul(hex ? a + 2 : a, &end, hex ? 16 : 10);
                if (*end || errno || u > 0xFFFFFFFFul)
                    fail(lineno, "not a matrix mode", text);
                v = (long)u;
            }
            glMatrixMode((GLenum)v);
            continue;
        } else
            fail(lineno, "unknown command", text);

        if (n - 1 != want)
            fail(lineno, "wrong number of arguments", text);
        for (int i = 0; i < want; i++)
            if (!parse_number(tok[i + 1], &d[i], &f[i]))
                fail(lineno, "not a number", text);

        if (!strcmp(cmd, "identity")) glLoadIdentity();
        else if (!strcmp(cmd, "push")) glPushMatrix();
        else if (!strcmp(cmd, "pop")) glPopMatrix();
        else if (!strcmp(cmd, "print")) print_matrix();
        else if (!strcmp(cmd, "error")) print_error();
        else if (!strcmp(cmd, "depth")) print_depth();
        else if (!strcmp(cmd, "reset")) fresh_context();
        else if (!strcmp(cmd, "translate")) glTranslatef(f[0], f[1], f[2]);
        else if (!strcmp(cmd, "translated")) glTranslated(d[0], d[1], d[2]);
        else if (!strcmp(cmd, "scale")) glScalef(f[0], f[1], f[2]);
        else if (!strcmp(cmd, "scaled")) glScaled(d[0], d[1], d[2]);
        else if (!strcmp(cmd, "rotate")) glRotatef(f[0], f[1], f[2], f[3]);
        else if (!strcmp(cmd, "rotated")) glRotated(d[0], d[1], d[2], d[3]);
        else if (!strcmp(cmd, "perspective")) gluPerspective(d[0], d[1], d[2], d[3]);
        else if (!strcmp(cmd, "frustum")) glFrustum(d[0], d[1], d[2], d[3], d[4], d[5]);
        else if (!strcmp(cmd, "ortho")) glOrtho(d[0], d[1], d[2], d[3], d[4], d[5]);
        else if (!strcmp(cmd, "lookat")) gluLookAt(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8]);
        else if (!strcmp(cmd, "mult")) glMultMatrixf(f);
        else if (!strcmp(cmd, "load")) glLoadMatrixf(f);
        else if (!strcmp(cmd, "multd")) glMultMatrixd(d);
        else if (!strcmp(cmd, "loadd")) glLoadMatrixd(d);
    }
    fflush(stdout);
    if (ctx)
        OSMesaDestroyContext(ctx);
    return 0;
}
